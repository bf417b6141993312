# lua: filled in by its issue.
