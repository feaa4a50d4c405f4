"""The lattice's thickness-averaged sigma_xx between the cracks of examples/stress/in.stress runs
against Hashin's prediction (tools/pyrocrack/theory/hashin.py), one panel per profile; prints the
numbers docs/stress.md quotes."""
import argparse

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from pyrocrack.theory import hashin


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("profiles", nargs="+")
    parser.add_argument("-o", "--output", default="stress-between-cracks.png")
    args = parser.parse_args()
    fig, axes = plt.subplots(1, len(args.profiles), figsize=(5.4 * len(args.profiles), 4.3),
                             squeeze=False)
    for ax, path in zip(axes[0], args.profiles):
        p = hashin.read_profile(path)
        x0, x1, x2, _ = p["faces"]
        inside = (p["x"] > x1) & (p["x"] < x2)
        xs = np.linspace(x1, x2, 801)
        t = p["t"]
        nominal = hashin.profile_bar(p, t)
        bars = hashin.profile_bar(p, p["t_bars"])
        scale = p["sigma_inf"]
        u = lambda x: (x - x1) / t
        ax.plot(u(p["x"][inside]), p["sxx"][inside] / scale, "o", ms=3.5, color="k",
                label="lattice (thickness average per bin of width s)")
        ax.plot(u(xs), nominal.sigma_xx(xs - x0) / scale, "-", color="tab:blue",
                label=f"Hashin, 2t$_1$ = t = {t:.2f} s (boundary rows)")
        ax.plot(u(xs), bars.sigma_xx(xs - x0) / scale, "--", color="tab:red",
                label=f"Hashin, 2t$_1$ = t + 2h = {p['t_bars']:.2f} s (between the bars)")
        ax.axhline(1.0, color="0.6", lw=0.8)
        ax.set_xlabel(f"distance from the left crack x / t   (ply thickness t = {t:.2f} s)")
        ax.set_ylabel(r"$\sigma_{xx}$ / (E $\beta\, \varepsilon$)" +
                      f"\n(E $\\beta\\,\\varepsilon$ = {scale:.4g} force/length, k = {p['k']:g})")
        gap = x2 - x1
        ax.set_title(f"crack spacing 2a = {gap:.0f} s = {gap / t:.2f} t, ny = {p['ny']:.0f}, "
                     rf"$\varepsilon$ = {p['eps']:g}", fontsize=9)
        ax.set_ylim(0.0, 1.15)
        ax.legend(fontsize=7.5, loc="lower center")
        centre = 0.5 * (x1 + x2)
        far = 0.5 * (x0 + x1)
        lat_mid = np.interp(centre, p["x"], p["sxx"]) / scale
        lat_far = np.interp(far, p["x"], p["sxx"]) / scale
        print(f"{path}: gap/t = {gap / t:.3f}: mid-segment lattice {lat_mid:.4f} "
              f"Hashin(t) {nominal.sigma_xx(centre - x0)[0] / scale:.4f} "
              f"Hashin(t+2h) {bars.sigma_xx(centre - x0)[0] / scale:.4f}; "
              f"outer-segment middle lattice {lat_far:.4f} "
              f"Hashin(t) {nominal.sigma_xx(far - x0)[0] / scale:.4f} "
              f"Hashin(t+2h) {bars.sigma_xx(far - x0)[0] / scale:.4f}")
        for name, bar in (("t", nominal), ("t+2h", bars)):
            d = p["sxx"][inside] / scale - bar.sigma_xx(p["x"][inside] - x0) / scale
            print(f"   between the cracks, lattice - Hashin({name}): rms {np.sqrt(np.mean(d * d)):.4f}"
                  f" max |.| {np.abs(d).max():.4f}")
    fig.tight_layout()
    fig.savefig(args.output, dpi=130)
    print("wrote", args.output)


if __name__ == "__main__":
    main()
