version: 1
name: park
description: >
  Phase 4. Along the garage axis into the garage at the slow speed, stop, and beep.
root:
  Sequence:
    name: Park
    children:
      - Park
      - Stop
      - Beep: {sound: cleaning_end}
