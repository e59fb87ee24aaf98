"""The `franklin` command's exit codes, as shells and scripts read them."""

EXIT_OK = 0
EXIT_MISSION_FAILED = 1  # the mission ran and failed, the robot stopped
EXIT_BAD_INPUT = 2  # a bad file, key or argument, said in one line; nothing ran
EXIT_INTERNAL = 3  # a bug of ours, said in one line
EXIT_INTERRUPTED = 130  # Ctrl-C: 128 + SIGINT, as shells report it
