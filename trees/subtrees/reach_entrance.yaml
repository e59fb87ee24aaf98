version: 1
name: reach_entrance
description: >
  Phase 3. Once the gate is known, drive around obstacles to the staging point in front
  of the entrance and check the gate is where the map says. An attempt that fails or
  runs out of time is followed by a recovery (back up, look all round: the map and the
  garage estimate are refreshed), then tried again, `recoveries` times at most.
parameters:
  recoveries: 2
  look: true         # look at unviewed ground beside each path before driving over it
root:
  Recovery:
    name: Reach the entrance
    retries: $recoveries
    children:
      - Timeout:
          name: One attempt
          duration: config:behaviours.reach_time_limit
          child:
            Sequence:
              name: To the entrance
              children:
                - include: see_the_gate.yaml
                  with: {look: $look}
                - GateKnown              # two pillars seen is not enough: they must form the gate
                - SetApproachGoal
                - GoToGoal: {look: $look}
                - VerifyEntrance
      - Sequence:
          name: Back up and look around
          children:
            - BackUp
            - LookAround
