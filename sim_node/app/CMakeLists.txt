# sim_node/app: filled in by its issue.
