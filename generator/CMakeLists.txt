# generator: see docs/architecture.md
