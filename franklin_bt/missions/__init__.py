"""Whole missions: a tree on the simulated or the lab robot, with recording, result files
and pictures; and a recording replayed through a tree."""
