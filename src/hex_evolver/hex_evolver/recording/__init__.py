"""Recording trials to MCAP (both trial paths write the same files), replaying and filming them."""
