#!/usr/bin/python3
"""Figures of one run folder, like the paper's Figs. 3-5, plus the observer's estimates and the
Monte Carlo distributions. Usage: plot_run.py RUN_DIR. Reads history_<controller>.csv and
monte_carlo.csv (if present); writes PNGs into RUN_DIR."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

CHANNELS = ["mu", "alpha", "beta"]
SURFACES = ["aileron", "elevator", "rudder"]
STYLE = {"baseline": dict(color="tab:blue", ls="--"), "proposed": dict(color="tab:red", ls="-")}
LABEL = {"baseline": "FTC without fixed-time observer", "proposed": "proposed FTC"}


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return {}
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def save(fig, folder, name):
    fig.tight_layout()
    fig.savefig(os.path.join(folder, name), dpi=110)
    plt.close(fig)


def plot_histories(folder, runs):
    t_any = next(iter(runs.values()))["t_s"]
    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for i, ch in enumerate(CHANNELS):
        ax = axes[i]
        ax.plot(t_any, next(iter(runs.values()))[ch + "_ref_deg"], color="k", lw=1, label="reference")
        for name, h in runs.items():
            ax.plot(h["t_s"], h[ch + "_deg"], label=LABEL[name], **STYLE[name])
        ax.set_ylabel(ch + " [deg]")
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="best", fontsize=8)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle("Responses of mu, alpha, beta (cf. paper Fig. 3)")
    save(fig, folder, "fig3_responses.png")

    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for i, ch in enumerate(CHANNELS):
        for name, h in runs.items():
            err = [a - b for a, b in zip(h[ch + "_deg"], h[ch + "_ref_deg"])]
            axes[i].plot(h["t_s"], err, label=LABEL[name], **STYLE[name])
        axes[i].set_ylabel("e_" + ch + " [deg]")
        axes[i].grid(True, alpha=0.3)
    axes[0].legend(loc="best", fontsize=8)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle("Tracking errors (true, noise-free; cf. paper Fig. 4)")
    save(fig, folder, "fig4_tracking_errors.png")

    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for i, s in enumerate(SURFACES):
        for name, h in runs.items():
            axes[i].plot(h["t_s"], h["defl_" + s + "_deg"], label=LABEL[name] + " (surface)", **STYLE[name])
            axes[i].plot(h["t_s"], h["cmd_" + s + "_deg"], lw=0.6, alpha=0.6,
                         color=STYLE[name]["color"], label=LABEL[name] + " (command)")
        axes[i].set_ylabel(s + " [deg]")
        axes[i].grid(True, alpha=0.3)
    axes[0].legend(loc="best", fontsize=7)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle("Control signals (cf. paper Fig. 5)")
    save(fig, folder, "fig5_control_signals.png")

    if "proposed" in runs:
        h = runs["proposed"]
        for which, unit in (("delta1", "rad/s"), ("delta3", "rad/s^2")):
            fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
            for i, ch in enumerate(CHANNELS):
                axes[i].plot(h["t_s"], h[which + "_true_" + ch], color="k", lw=1, label="true")
                axes[i].plot(h["t_s"], h[which + "_hat_" + ch], color="tab:red", lw=1,
                             label="observer estimate")
                axes[i].set_ylabel(which + "_" + ch + " [" + unit + "]")
                axes[i].grid(True, alpha=0.3)
            axes[0].legend(loc="best", fontsize=8)
            axes[-1].set_xlabel("t [s]")
            title = "Delta_1 and its estimate z2" if which == "delta1" else "Delta_3 and its estimate z4"
            fig.suptitle(title + " (proposed FTC)")
            save(fig, folder, "observer_" + which + ".png")


def median_ci(folder):
    """The 95 % bootstrap interval of the median improvement per channel, from summary.json."""
    import json
    try:
        with open(os.path.join(folder, "summary.json")) as f:
            imp = json.load(f)["monte_carlo"]["improvement_pct"]
        return imp["median"], imp["median_ci95"]
    except (OSError, KeyError, ValueError):
        return None, None


def plot_monte_carlo(folder, mc):
    """Both controllers' sigma distributions (top) and the paired improvement (bottom)."""
    fig, axes = plt.subplots(2, 3, figsize=(12, 7))
    median, ci = median_ci(folder)
    for i, ch in enumerate(CHANNELS):
        base, prop = mc["baseline_" + ch + "_deg"], mc["proposed_" + ch + "_deg"]
        hi = max(max(base), max(prop))
        bins = [hi * k / 40.0 for k in range(41)]
        ax = axes[0][i]
        ax.hist(base, bins=bins, alpha=0.55, color=STYLE["baseline"]["color"], label=LABEL["baseline"])
        ax.hist(prop, bins=bins, alpha=0.55, color=STYLE["proposed"]["color"], label=LABEL["proposed"])
        ax.set_title("sigma_%d (%s) [deg]" % (i + 1, ch))
        ax.set_ylabel("runs")
        ax.grid(True, alpha=0.3)
        imp = [100.0 * (1.0 - p / b) if b > 0 else float("nan") for p, b in zip(prop, base)]
        ax = axes[1][i]
        ax.hist(imp, bins=40, color="tab:gray")
        if median is not None:
            ax.axvline(median[i], color="k", lw=1.5, label="median %.1f %%" % median[i])
            ax.axvspan(ci[0][i], ci[1][i], color="tab:green", alpha=0.3,
                       label="95 %% CI [%.1f, %.1f]" % (ci[0][i], ci[1][i]))
            ax.legend(loc="upper left", fontsize=7)
        ax.set_xlabel("improvement 100 (1 - proposed/baseline) [%]")
        ax.grid(True, alpha=0.3)
    axes[0][0].legend(loc="best", fontsize=7)
    fig.suptitle("Monte Carlo: %d paired runs" % len(mc["run"]))
    save(fig, folder, "monte_carlo_sigma.png")


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_run.py RUN_DIR")
    folder = sys.argv[1]
    runs = {}
    for name in ("baseline", "proposed"):
        path = os.path.join(folder, "history_%s.csv" % name)
        if os.path.exists(path):
            runs[name] = read_csv(path)
    if runs:
        plot_histories(folder, runs)
    mc_path = os.path.join(folder, "monte_carlo.csv")
    if os.path.exists(mc_path):
        plot_monte_carlo(folder, read_csv(mc_path))


if __name__ == "__main__":
    main()
