"""VLN-CE discrete actions (habitat_extensions/config/vlnce_task.yaml ``POSSIBLE_ACTIONS`` order)."""

STOP, FORWARD, LEFT, RIGHT = 0, 1, 2, 3
NAMES = ("STOP", "MOVE_FORWARD", "TURN_LEFT", "TURN_RIGHT")
