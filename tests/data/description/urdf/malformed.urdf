<?xml version="1.0"?>
<!-- Test fixture: not well-formed XML (the link element is never closed). -->
<robot name="broken">
  <link name="base">
</robot>
