"""zumotwin's studies of experiments, in Python: statistics over many trials of the C++ twin.

Each subcommand module (run as `zumotwin <name> ...`, which starts `python3 -m zumotwin.<module>`)
runs its trials through the `zumotwin` binary named by $ZUMOTWIN_BIN and reads what it writes.
`common` holds what they share: the error contract and the way to the binary.
"""
