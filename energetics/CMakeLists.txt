# amos_energetics: filled in by its issue.
