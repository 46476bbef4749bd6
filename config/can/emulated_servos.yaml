# CAN mapping of the three surface servos (protocol: actuator_bridge/README.md, DBC:
# config/hgv_actuators.dbc). Read by the bridge's CAN half and by hgv_servo_emulator.
# A real servo on can0 whose protocol has this shape needs a copy of this file with its interface,
# IDs, data IDs, scaling and byte order: no code change. The `emulator:` section is read only by
# the emulator.

bus:
  backend: socketcan
  interface: vcan0
  bitrate_emulation_bps: 0        # 0: off; 500000 or 1000000 makes the emulator serialize frames

e2e:
  profile: p11                    # p11: CRC-8 SAE J1850 (0x1D); p22: CRC-8H2F (0x2F)
  data_id_mode: nibble            # p11: nibble (data ID bits 8..11 sent in byte 1) or both
  max_delta_counter: 2            # one lost frame tolerated (counted), two rejected

timing:
  command_period_s: 0.001         # one bridge step; lockstep servos take step x period as time
  heartbeat_period_s: 0.05
  heartbeat_timeout_s: 0.25       # bridge: servo silent -> fail-safe
  feedback_timeout_s: 0.25        # bridge: commands unanswered -> fail-safe
  command_timeout_s: 0.25         # bridge: caller stopped -> fail-safe, keepalive every 1/4
  bus_off_confirm_s: 0.1          # bridge: bus-off from the interface's state, this long

failsafe:
  mode: hold_last                 # hold_last or neutral
  latch: false                    # true: stay in fail-safe until reset

run_start:                        # before step 0 of every run (actuator_bridge/README.md)
  enabled: true
  tolerance_deg: 0.05             # each surface within this of its initial_deg ...
  still_degps: 0.5                # ... and slower than this ...
  settle_commands: 10             # ... in this many consecutive answers
  max_commands: 3000              # then the start fails, naming the surface
  answer_timeout_s: 0.1           # an unanswered run-start command is sent again

model_check:                      # lockstep: feedback vs the configured servo model
  enabled: true
  tolerance_deg: 0.05
  fatal: false                    # true: the first divergent step ends the run

defaults:                         # every servo, unless it sets its own
  byte_order: little_endian
  deflection_deg_per_bit: 0.01
  rate_degps_per_bit: 0.1
  gain_per_bit: 0.005
  bias_deg_per_bit: 0.01
  command_range_deg: [-30, 30]
  feedback_range_deg: [-35, 35]
  feedback_rate_limit_degps: 400
  neutral_deg: 0
  # initial_deg: 0                # where each run starts; default neutral_deg

servos:
  aileron:
    command:   {id: 0x110, data_id: 0x310}
    fault:     {id: 0x120, data_id: 0x320}
    feedback:  {id: 0x210, data_id: 0x410}
    heartbeat: {id: 0x710, data_id: 0x510}
  elevator:
    command:   {id: 0x111, data_id: 0x311}
    fault:     {id: 0x121, data_id: 0x321}
    feedback:  {id: 0x211, data_id: 0x411}
    heartbeat: {id: 0x711, data_id: 0x511}
  rudder:
    command:   {id: 0x112, data_id: 0x312}
    fault:     {id: 0x122, data_id: 0x322}
    feedback:  {id: 0x212, data_id: 0x412}
    heartbeat: {id: 0x712, data_id: 0x512}

emulator:
  clock: lockstep                 # lockstep (servo time = step x period) or realtime
  servo_period_s: 0.001           # servo loop substep
  feedback_period_s: 0.002        # realtime clock only
  # The servo model (bandwidth, position and rate limits) is the scenario's `actuators:` section:
  # hil_launcher hands it to the emulator; run by hand, the emulator uses the paper's servo
  # (40/(s+40), 30 deg, 200 deg/s; actuator::ServoParams).
  command_timeout_s: 0.5          # the servo's own; > bridge command_timeout_s x 1.25
  command_timeout_failsafe: hold_last
  fault_profile: none             # initial profile; the fault command frame selects by index
  fault_profiles:                 # index 0 is the built-in "none"
    - name: paper                 # index 1: eqs. (41)-(43)
      paper: true
    - name: rudder_half_gain      # index 2: an example of a configured profile
      surfaces:
        rudder:
          mode: gain_bias
          gain: {before: 1, start: 0.5, end: 0.5, t_start_s: 1, t_end_s: 1}
          bias_deg: {before: 0, start: 2, end: 2, t_start_s: 1, t_end_s: 1}
