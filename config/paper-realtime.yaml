# The paper's scenario (config/paper.yaml) on the distributed bench in REAL TIME: the plant on
# absolute 1 kHz deadlines, every hop timed (latency.json, latency_hist.png in the run folder),
# the CAN bus as cannelloni frames over UDP on this host (no SocketCAN needed).
# Only what differs from paper.yaml is here: `extends:` reads paper.yaml first, then these keys
# (mappings merge key by key, lists and scalars replace; a key paper.yaml does not allow is an
# error).
extends: paper.yaml

bench:
  mode: realtime              # lockstep (deterministic) | realtime (absolute deadlines)
  can:
    backend: cannelloni       # socketcan (vcan0, can0) | cannelloni (CAN frames over UDP)
    interface: auto           # cannelloni: auto (127.0.0.1, ports from the launcher's pid) or
                              # "local=IP:PORT,remote=IP:PORT" (the bridge's end)
  realtime:
    grace_s: 0.5              # start-up: misses reported apart
    lock_memory: true         # mlockall; refused -> warning
    timer_slack_ns: 1
    feedback_timeout_s: 0.1   # the plant holds the last positions after this (counted)
    schedule: chain           # chain (feedback of step k before release k+1) | pipelined
    # SCHED_FIFO 1..99 where permitted (refused: a warning, and latency.json says what was in
    # force). On a 2-core machine the whole chain shares CPU 1: in `chain` only one participant
    # is needed at a time, so the chain never needs two cores; a hand-off on one core wakes the
    # receiver without a cross-core interrupt (expensive on this virtual machine) and on a warm
    # cache, and CPU 0 is left to everything else (the launcher's recorder, builds). One priority
    # for all: rising priorities along the chain put every sender's remaining work (record,
    # heartbeat, middleware acks) in front of the plant, the last receiver, and measured slower.
    # Three consecutive benchmark runs (load 5.6 to 6.3; chain loop p50 / misses): all on CPU 1
    # 353 us / 3.0 %; split over both CPUs 466 us / 5.7 %; any CPU 703 us / 12.2 %
    # (bench/tools/latency/README.md).
    plant: {rate_hz: 1000, fifo_priority: 80, cpus: [1]}
    controller: {fifo_priority: 80, cpus: [1], slow_every: 0, slow_us: 0}
    bridge: {fifo_priority: 80, cpus: [1]}
    servo_emulator: {fifo_priority: 80, cpus: [1]}
