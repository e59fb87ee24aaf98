version: 1
name: find_and_park
description: >
  Task variant 2: the garage is somewhere around the robot, maybe behind it or showing its
  back. Find it, get in front of the entrance, park.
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
                - include: subtrees/park.yaml
