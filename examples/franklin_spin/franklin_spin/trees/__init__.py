"""The plugin's trees: `franklin run franklin_spin:spin_then_park ...`."""
