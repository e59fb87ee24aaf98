version: 1
name: reach_entrance
description: >
  Phase 3. Once the gate is known, drive around obstacles to the staging point in front
  of the entrance and check the gate is where the map says. Retried as a whole.
parameters:
  attempts: 3
root:
  Retry:
    name: Reach the entrance
    num_failures: $attempts
    child:
      Sequence:
        name: To the entrance
        children:
          - include: see_the_gate.yaml
          - GateKnown              # two pillars seen is not enough: they must form the gate
          - SetApproachGoal
          - GoToGoal
          - VerifyEntrance
