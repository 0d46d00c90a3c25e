"""One module per CLI command. Module level imports stay light (typer, stdlib only)."""
