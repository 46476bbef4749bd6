# The paper's scenario (config/paper.yaml) on the bench across hosts: plant, flight controller and
# the CAN side (actuator bridge + servo emulator) each on a machine of its own, discovery through
# the Fast DDS Discovery Server only. Here the machines are network namespaces the launcher makes
# for the run (kind: netns, needs root); on real machines give each `kind: remote` and its
# `address`, and the launcher prints the command to start each participant there.
# README.md, "Running on several machines".
extends: paper.yaml

bench:
  can:
    backend: cannelloni        # the bridge and the servos on one host, over its loopback
  hosts:
    lab:                       # the launcher's host: 198.51.100.1 (the hub) with netns hosts
      kind: local
      participants: [discovery_server]
    sim:                       # 198.51.100.10
      kind: netns
      participants: [plant]
      # netem: {delay_ms: 0.2, loss_pct: 0}   # what this host sends, by the bench's link
      #                                       # emulator (shaper: tc-netem needs sch_netem)
    flight_computer:           # 198.51.100.11
      kind: netns
      participants: [controller]
    rig:                       # 198.51.100.12
      kind: netns
      participants: [bridge, servo_emulator]
