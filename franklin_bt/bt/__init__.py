"""The behaviour-tree machinery: tree files, node specs and the registry, the blackboard
keys, the runner and its tick log, tree pictures. It stands on core, skills (to log their
values) and the robot interface."""
