"""An example franklin_bt plugin: `SpinInPlace`, `SpunAtLeast`, the key `spin_turns`, the
config section `spin` and the tree `spin_then_park` (docs/writing-behaviours.md of
franklin_bt walks through it)."""
