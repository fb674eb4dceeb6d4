# tests/ros: see below
