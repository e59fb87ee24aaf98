version: 1
name: find_and_park
description: >
  Task variant 2: the garage is somewhere around the robot, maybe behind it or showing its
  back. Find it, get in front of the entrance, park.
root:
  Sequence:
    name: Franklin
    memory: false          # sense on every tick, then carry on with the mission
    children:
      - Localise
      - Perceive
      - Sequence:
          name: Mission
          children:
            - WaitForButton
            - BumperGuard:   # a press stops the base at once; then back off and start the
                recovery: back_off   # phases again (they skip what is done), twice at most
                child:
                  EmergencyStop:     # nothing ahead in the cloud, and never driving blind
                    child:
                      Sequence:
                        name: Phases
                        children:
                          - include: subtrees/find_garage.yaml
                          - include: subtrees/reach_entrance.yaml
                          - include: subtrees/park.yaml
