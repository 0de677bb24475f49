#!/usr/bin/python3
"""Rate-halving check of the quasi-static shear (docs/results.md, "Rate halving").

Runs scenes/protocol/prepare.toml for four seeds, shears the v_i = 0.751
state of each at |rate| = 100/s and at 50/s, and compares sigma_dev/k*,
P/k*, F_dev and C* along eps_dev.  The claim: halving the rate changes each
curve, as an rms difference over eps_dev in [0, 0.1] and over the four
seeds, by less than two samples (seeds) at the same rate differ, the rms
over all six pairs of the four samples at 50/s, i.e. the rate effect is
below the sample's own fluctuations.  (One pair, of rates or of samples, is
too noisy an estimate of either: with one seed at both rates C*'s rate
effect came out from 0.84 to 1.82 times the spread in earlier
realisations.)  (The rms,
not the largest difference: after the first large rearrangement two runs
decorrelate, chaotically, and the largest difference of two noisy curves is
dominated by when their jumps happen.)  Exit status 1 if it does not hold.

    /usr/bin/python3 studies/rate_halving.py VERIDEM WORKDIR [--plot PNG]
"""
import concurrent.futures
import os
import subprocess
import sys

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENES = os.path.join(ROOT, "scenes", "protocol")
QUANTITIES = [("stress_dev", "σ_dev/k*", True), ("pressure", "P/k*", True), ("fabric_dev", "F_dev", False),
              ("coordination_nonrattler", "C*", False)]


def run(veridem, scene, cwd):
    subprocess.run([veridem, "run", scene, "-q"], cwd=cwd, check=True, stdout=subprocess.DEVNULL)


def prepared(veridem, work, seed):
    name = f"prepare-{seed}.h5"
    if not os.path.exists(os.path.join(work, name)):
        text = open(os.path.join(SCENES, "prepare.toml")).read()
        text = text.replace("seed = 20261214", f"seed = {seed}").replace('file = "prepare.h5"', f'file = "{name}"')
        open(os.path.join(work, f"prepare-{seed}.toml"), "w").write(text)
        run(veridem, f"prepare-{seed}.toml", work)
    return name


def sheared(veridem, work, seed, rate):
    name = f"shear-{seed}-{rate}.h5"
    if not os.path.exists(os.path.join(work, name)):
        text = open(os.path.join(SCENES, "shear-0.751.toml")).read()
        text = text.replace('file = "prepare.h5"', f'file = "{prepared(veridem, work, seed)}"')
        text = text.replace("strain_rate = -100", f"strain_rate = -{rate}").replace('"shear-0.751.h5"', f'"{name}"')
        open(os.path.join(work, f"shear-{seed}-{rate}.toml"), "w").write(text)
        run(veridem, f"shear-{seed}-{rate}.toml", work)
    return os.path.join(work, name)


def curves(path):
    with h5py.File(path, "r") as f:
        k_star = f.attrs["k_star"]
        stage = [s for s in f["stages"] if s.endswith("_shear")][0]
        series = f["stages"][stage]["series"]
        eps = series["strain_dev"][()] - series["strain_dev"][0]
        out = {"inertial_number": np.median(series["inertial_number"][()][1:])}
        for key, _, stress in QUANTITIES:
            out[key] = (eps, series[key][()] / (k_star if stress else 1))
    return out


def main():
    veridem, work = os.path.abspath(sys.argv[1]), sys.argv[2]
    os.makedirs(work, exist_ok=True)
    seeds = (20261214, 20261215, 20261216, 20261217)
    with concurrent.futures.ThreadPoolExecutor(2) as pool:  # two runs at a time: the machine has 2 cores
        list(pool.map(lambda seed: prepared(veridem, work, seed), seeds))
        runs = list(pool.map(lambda sr: sheared(veridem, work, *sr), [(seed, rate) for rate in (100, 50) for seed in seeds]))
    fast, slow = [curves(path) for path in runs[:4]], [curves(path) for path in runs[4:]]
    pairs = [(i, j) for i in range(len(slow)) for j in range(i + 1, len(slow))]
    grid = np.linspace(0, 0.1, 201)
    ok = True
    median = lambda runs: np.median([c["inertial_number"] for c in runs])  # noqa: E731
    print(f"median inertial number: rate 100/s {median(fast):.2e}, 50/s {median(slow):.2e}")
    print(f"{'quantity':10} {'rms rate 100 - rate 50':>24} {'rms over seed pairs':>22}  {'(largest: rate, seed)':>24}  verdict")
    for key, label, _ in QUANTITIES:
        at = lambda c: np.interp(grid, *c[key])
        rms = lambda d: np.sqrt(np.mean(d ** 2))
        rate_effect = np.sqrt(np.mean([rms(at(f) - at(s)) ** 2 for f, s in zip(fast, slow)]))
        sample_spread = np.sqrt(np.mean([rms(at(slow[i]) - at(slow[j])) ** 2 for i, j in pairs]))
        largest = (max(np.max(np.abs(at(f) - at(s))) for f, s in zip(fast, slow)),
                   max(np.max(np.abs(at(slow[i]) - at(slow[j]))) for i, j in pairs))
        verdict = "ok" if rate_effect <= sample_spread else "RATE EFFECT ABOVE SAMPLE SPREAD"
        ok &= rate_effect <= sample_spread
        print(f"{label:10} {rate_effect:24.3e} {sample_spread:22.3e}  {largest[0]:11.3e} {largest[1]:11.3e}  {verdict}")
    if "--plot" in sys.argv:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, 4, figsize=(15, 3.4))
        for ax, (key, label, _) in zip(axes, QUANTITIES):
            for f, s, name, colour in zip(fast, slow, "ABCD", ("tab:blue", "tab:orange", "tab:green", "tab:red")):
                ax.plot(*f[key], "-", color=colour, lw=1, label=f"seed {name}, 100/s")
                ax.plot(*s[key], "--", color=colour, lw=1, label=f"seed {name}, 50/s")
            ax.set_xlabel("ε_dev (from the v = 0.751 state)")
            ax.set_ylabel(label)
        axes[0].legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(sys.argv[sys.argv.index("--plot") + 1], dpi=110)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
