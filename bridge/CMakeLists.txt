# amos_bridge: filled in by its issue.
