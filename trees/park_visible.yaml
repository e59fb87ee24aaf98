version: 1
name: park_visible
description: >
  Task variant 1: the robot starts where it sees the entrance. On the button it drives
  to the point in front of the entrance and parks.
root:
  Sequence:
    name: Franklin
    memory: false          # sense on every tick, then carry on with the mission
    children:
      - Localise
      - Perceive
      - BumperGuard:
          child:
            Sequence:
              name: Mission
              children:
                - WaitForButton
                - include: subtrees/reach_entrance.yaml
                - include: subtrees/park.yaml
