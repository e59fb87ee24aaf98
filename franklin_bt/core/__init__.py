"""The core every layer stands on: geometry, the config and its schema, errors, hostile
input guards, the camera and garage models. It imports nothing else of franklin_bt."""
