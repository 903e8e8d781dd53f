# amos_reports: filled in by its issue.
