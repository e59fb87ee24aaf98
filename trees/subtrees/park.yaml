version: 1
name: park
description: >
  Phase 4. Along the garage axis into the garage at the slow speed, stop, and beep,
  within the phase's time limit.
root:
  Timeout:
    name: Park in time
    duration: config:behaviours.park_time_limit
    child:
      Sequence:
        name: Park
        children:
          - Park
          - Stop
          - Beep: {sound: cleaning_end}
