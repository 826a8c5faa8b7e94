"""Command-line entry points: parse, refuse bad input with exit 2, call the rooms."""
