# vcan tests: filled in below
