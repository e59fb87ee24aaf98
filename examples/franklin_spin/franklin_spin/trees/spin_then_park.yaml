version: 1
name: spin_then_park
description: >
  Task variant 1 with a look all round first: on the button the robot spins once on the
  spot, checks it did, then reaches the entrance and parks with franklin's own phases,
  included by their collection name.
parameters: {turns: 1.0}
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
            - BumperGuard:
                recovery: back_off
                child:
                  EmergencyStop:
                    child:
                      Sequence:
                        name: Phases
                        children:
                          - OneShot:             # spin once, even if a bumper restarts the phases
                              child:
                                Sequence:
                                  name: Look all round
                                  children:
                                    - SpinInPlace: {turns: $turns}
                                    - SpunAtLeast: {turns: 0.9}  # it ends within spin.finish_tolerance
                          - include: franklin:subtrees/reach_entrance.yaml
                            with: {look: false}  # variant 1: nothing between robot and entrance
                          - include: franklin:subtrees/park.yaml
