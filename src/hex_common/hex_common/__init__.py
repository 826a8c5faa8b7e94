"""The shared contract of the hex_* packages (see contract.py); importing it loads no physics engine."""
