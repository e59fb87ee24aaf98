version: 1
name: park_with_obstacles
description: >
  Task variant 3: as variant 2, with obstacle cylinders in the way. The map remembers
  every obstacle it has seen and A* plans around them; touching one fails the run.
root:
  Sequence:
    name: Franklin
    memory: false
    children:
      - Localise
      - Perceive
      - BumperGuard:
          child:
            Sequence:
              name: Mission
              children:
                - WaitForButton
                - include: subtrees/find_garage.yaml
                - include: subtrees/reach_entrance.yaml
                  with: {attempts: 4}
                - include: subtrees/park.yaml
