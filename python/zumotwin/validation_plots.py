"""The PNG plots of `zumotwin validate`: each record's replica distributions with the real value and
its intervals, the rank histograms and coverage rates over records, and path distances over time."""

import io
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from zumotwin import ensemble  # noqa: E402


def save(fig, path):
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90)
    plt.close(fig)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".part")
    tmp.write_bytes(buf.getvalue())
    tmp.replace(path)


def grid(n, width=3.4, height=2.6):
    cols = min(4, n)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(width * cols, height * rows), squeeze=False)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    return fig, list(axes.flat[:n])


def record_outcomes(path, rec_id, values, rows):
    fig, axes = grid(len(rows))
    for ax, r in zip(axes, rows):
        x = np.asarray(values[r["outcome"]], dtype=float)
        lo90, hi90 = _finite(r["pi90_low"], x), _finite(r["pi90_high"], x)
        lo50, hi50 = _finite(r["pi50_low"], x), _finite(r["pi50_high"], x)
        ax.axvspan(lo90, hi90, color="tab:blue", alpha=0.12, label="90 % interval")
        ax.axvspan(lo50, hi50, color="tab:blue", alpha=0.25, label="50 % interval")
        ax.hist(x, bins=min(20, max(5, len(x) // 2)), color="tab:blue", alpha=0.8,
                label=f"replicas (N = {len(x)})")
        ax.axvline(r["real"], color="tab:red", lw=2, label="real")
        ax.set_title(f"{r['outcome']}\nrank {r['rank']} of {r['replicas']}", fontsize=8)
        ax.tick_params(labelsize=7)
    axes[0].legend(fontsize=6)
    fig.suptitle(f"{rec_id}: replica distributions and the real outcome", fontsize=9)
    fig.tight_layout()
    save(fig, path)


def _finite(v, x):
    if math.isinf(v):
        return float(np.min(x)) if v < 0 else float(np.max(x))
    return v


def rank_histograms(path, rows, summary):
    fig, axes = grid(len(summary))
    for ax, s in zip(axes, summary):
        rs = [r for r in rows if r["outcome"] == s["outcome"]]
        obs, exp = ensemble.rank_histogram([r["rank"] for r in rs], [r["replicas"] for r in rs],
                                           s["bins"])
        edges = np.linspace(0, 1, s["bins"] + 1)
        ax.bar(edges[:-1], obs, width=1 / s["bins"], align="edge", color="tab:blue",
               edgecolor="white", label="records")
        ax.step(edges, np.append(exp, exp[-1]), where="post", color="k", lw=1,
                label="uniform (calibrated)")
        ax.set_xlim(0, 1)
        ax.set_xlabel("rank / (N + 1)", fontsize=7)
        ax.set_title(f"{s['outcome']}: p = {s['p_uniform']:.3f}, {s['verdict']}", fontsize=8)
        ax.tick_params(labelsize=7)
    axes[0].legend(fontsize=6)
    fig.suptitle("Rank histograms over records (flat = calibrated; U = under-dispersed; "
                 "dome = over-dispersed; slope = biased)", fontsize=9)
    fig.tight_layout()
    save(fig, path)


def coverage(path, summary):
    fig, axes = plt.subplots(1, 2, figsize=(max(6, 0.9 * len(summary) + 3) * 1.0 * 2, 3.4),
                             squeeze=False)
    ys = np.arange(len(summary))
    for ax, tag in zip(axes[0], ("50", "90")):
        rate = np.array([s[f"rate{tag}"] for s in summary])
        lo = np.array([s[f"rate{tag}_low"] for s in summary])
        hi = np.array([s[f"rate{tag}_high"] for s in summary])
        nominal = np.array([s[f"nominal{tag}"] for s in summary])
        ax.errorbar(rate, ys, xerr=[rate - lo, hi - rate], fmt="o", color="tab:blue",
                    capsize=3, label="observed (95 % Clopper-Pearson)")
        ax.scatter(nominal, ys, marker="|", s=200, color="tab:red", label="nominal")
        ax.set_yticks(ys, [s["outcome"] for s in summary], fontsize=7)
        ax.set_xlim(-0.02, 1.02)
        ax.set_title(f"coverage of the {tag} % prediction intervals", fontsize=9)
    axes[0][0].legend(fontsize=6, loc="lower left")
    fig.tight_layout()
    save(fig, path)


def paths(path, rec_id, data):
    t, to_real, between = data
    n = len(to_real)
    pairs = np.asarray([between[i][j] for i in range(n) for j in range(n) if i != j])
    fig, ax = plt.subplots(figsize=(6, 3.4))
    for arr, colour, label in ((to_real, "tab:red", "real path to each replica"),
                               (pairs, "tab:blue", "replica to replica")):
        q = np.quantile(arr, [0.05, 0.5, 0.95], axis=0)
        ax.fill_between(t, q[0], q[2], color=colour, alpha=0.2)
        ax.plot(t, q[1], color=colour, label=f"{label}: median, 5-95 %")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("distance (m), mean over robots")
    ax.set_title(f"{rec_id}: distance between paths over time (N = {n})", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    save(fig, path)


def draw_all(folder, records, per_record, rows, summary):
    for rec in records:
        values, rrows, path_data = per_record[rec.id]
        record_outcomes(folder / f"{rec.id}_outcomes.png", rec.id, values, rrows)
        if path_data is not None:
            paths(folder / f"{rec.id}_paths.png", rec.id, path_data)
    rank_histograms(folder / "rank_histogram.png", rows, summary)
    coverage(folder / "coverage.png", summary)


