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
                          - include: subtrees/reach_entrance.yaml
                            with: {look: false}  # variant 1: nothing stands between the
                            # robot and the entrance it sees (task.md), so no looks aside
                          - include: subtrees/park.yaml
