#!/usr/bin/python3
"""Commands reach the emulated servos and feedback comes back step by step; the faults of
eqs. (41)-(43) show in the feedback as the profile says; the CAN round trip, with and without
bit-rate emulation."""
import math

from vcan_lib import Scenario

S = Scenario("servo loop on vcan")
RELAXED = S.relaxed_config("relaxed.yaml")
SURF = ["aileron", "elevator", "rudder"]


def simulate(sent_deg, period_s, substep_s=0.001, bandwidth=40.0, rate_limit=200.0):
    """First-order 40/(s+40) servo with rate limit, exact per substep: a second implementation."""
    x, out = 0.0, []
    n = round(period_s / substep_s)
    for u in sent_deg:
        for _ in range(n):
            target = u + (x - u) * math.exp(-bandwidth * substep_s)
            dx = max(-rate_limit * substep_s, min(rate_limit * substep_s, target - x))
            x += dx
        out.append(x)
    return out


# --- step by step -------------------------------------------------------------------------
S.section("lockstep: 400 steps, sine commands, every feedback matched by its step")
emu = S.emulator(config=RELAXED)
r = S.probe("--lockstep", "--steps", "400", "--command-deg", "1,-1,2", "--sine-amp-deg", "4",
            "--sine-freq-hz", "2", "--trace", "--step-timeout-ms", "1000", config=RELAXED)
S.stop(emu)
trace = r["trace"]
S.check(r["servos_seen"], "every servo's heartbeat seen before step 0")
S.check(r["steps_sent"] == 400 and r["steps_answered"] == 400,
        f"400 steps sent, {r['steps_answered']} answered with their own step")
S.check(all(row[8 + i] == row[0] for row in trace for i in range(3)),
        "each step's feedback echoes that step, for all three servos")
S.check(r["counters"]["rejected_total"] == 0, "no frame rejected")
for i in range(3):
    sim = simulate([row[2 + i] for row in trace], 0.001)
    err = max(abs(a - row[5 + i]) for a, row in zip(sim, trace))
    S.check(err <= 0.011, f"{SURF[i]}: feedback follows an independent 40/(s+40) model "
                          f"(max error {err:.4f} deg, quantisation 0.01)")
rtt = r["round_trip_us"]
print(f"  CAN round trip (command out -> feedback in), vcan ({S.where}), "
      f"{rtt['count']} samples: median {rtt['median']:.0f} us, p90 {rtt['p90']:.0f} us, "
      f"p99 {rtt['p99']:.0f} us, max {rtt['max']:.0f} us")
if S.where == "user-mode-linux":
    print("  (measured inside user-mode Linux: one slow guest CPU, not a performance figure)")
S.check(rtt["count"] >= 1000 and rtt["min"] > 0, "round trip measured from kernel timestamps")

# --- faults of eqs. (41)-(43) ---------------------------------------------------------------
S.section("paper faults, eqs. (41)-(43), with a run-time fault command on the rudder")


def lam(i, t):
    d = [0.3, 0.2, 0.2][i]
    return 1.0 if t < 4 else (0.7 - d if t >= 9 else 0.7 - (t - 4) / 5 * d)


def rho(i, t):
    a, b = [5, -9, 9][i], [4, 18, -19][i]
    return 0.0 if t < 4 else (a + b if t >= 9 else a + (t - 4) / 5 * b)


cfg = S.relaxed_config("t10ms.yaml", [("command_period_s: 0.001", "command_period_s: 0.01")])
emu = S.emulator("--fault-profile", "paper", config=cfg)
r = S.probe("--lockstep", "--steps", "1200", "--command-deg", "5,5,5", "--trace",
            "--step-timeout-ms", "1000", "--fault", "1000:rudder:gain_bias:0.5:2", config=cfg)
stats = S.stop(emu)
S.check(r["steps_answered"] == 1200, f"1200 steps answered ({r['steps_answered']})")
rows = {round((row[0] + 1) * 0.01, 2): row for row in r["trace"]}
tau, u = 1 / 40, 5.0
for t in (3.5, 6.5, 8.5):
    for i in range(2 if t > 10 else 3):
        want = lam(i, t - tau) * u + rho(i, t - tau)  # the lag trails the ramp by tau
        got = rows[t][5 + i]
        S.check(got is not None and abs(got - want) < 0.02, f"t={t} s {SURF[i]}: {got} deg, "
                                        f"lambda u + rho of eq. (4{1 + i}) says {want:.2f}")
for i, want in ((0, 0.4 * 5 + 9), (1, 0.5 * 5 + 9), (2, 0.5 * 5 + 2)):
    got = rows[12.0][5 + i]
    S.check(got is not None and abs(got - want) < 0.011, f"t=12 s {SURF[i]}: {got} deg, expected {want:.2f}"
            + (" (fault command at 10 s: lambda 0.5, rho 2 deg)" if i == 2 else ""))
hb = r["heartbeat"]
S.check(abs(hb["aileron"]["gain"] - 0.4) < 0.003 and abs(hb["aileron"]["bias_deg"] - 9) < 0.006,
        f"aileron heartbeat reports lambda {hb['aileron']['gain']}, rho {hb['aileron']['bias_deg']}")
S.check(abs(hb["rudder"]["gain"] - 0.5) < 0.003 and abs(hb["rudder"]["bias_deg"] - 2) < 0.006
        and hb["rudder"]["fault"] == 1, "rudder heartbeat reports the commanded gain/bias fault")
S.check(stats["rudder"]["fault_commands"] == 1, "the emulator took one fault command")

# --- bit-rate emulation -------------------------------------------------------------------
S.section("bit-rate emulation: worst-case frame time bounds the round trip from below")
medians = {}
for bitrate, frame_us in ((0, 0), (1000000, 135), (500000, 270)):
    emu = S.emulator("--bitrate", str(bitrate), name=f"emu{bitrate}", config=RELAXED)
    r = S.probe("--lockstep", "--steps", "300", "--command-deg", "1,1,1", "--step-timeout-ms",
                "1000", config=RELAXED)
    S.stop(emu)
    rtt = r["round_trip_us"]
    medians[bitrate] = rtt["median"]
    label = f"{bitrate // 1000} kbit/s" if bitrate else "off"
    print(f"  bit-rate emulation {label}: round trip median {rtt['median']:.0f} us, "
          f"min {rtt['min']:.0f} us, max {rtt['max']:.0f} us")
    S.check(r["steps_answered"] == 300, f"{label}: 300 steps answered")
    if bitrate:
        # A command and its feedback each take 135 bits on the wire before anything else.
        S.check(rtt["min"] >= 2 * frame_us, f"{label}: every round trip >= 2 frames = {2 * frame_us} us")
        by = r["round_trip_us_by_surface"]
        # Three commands go out together: the rudder's feedback waits behind five frames.
        S.check(by["rudder"]["median"] >= 6 * frame_us - 1,
                f"{label}: rudder round trip (median {by['rudder']['median']:.0f} us) >= 6 frames "
                f"= {6 * frame_us} us")
S.finish()
