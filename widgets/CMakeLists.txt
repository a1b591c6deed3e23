# Qt widgets, each a view of engine data (DESIGN.md). Filled as the GUI grows.
