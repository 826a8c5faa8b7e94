"""A run's report: analysis (pure), figures (matplotlib), and the Markdown document."""
