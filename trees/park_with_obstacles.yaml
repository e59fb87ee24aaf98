version: 1
name: park_with_obstacles
description: >
  Task variant 3: as variant 2, with obstacle cylinders in the way. The map remembers
  every obstacle it has seen and A* plans around them; the emergency stop catches what
  the map does not know yet.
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
                            with: {recoveries: 3}
                          - include: subtrees/park.yaml
