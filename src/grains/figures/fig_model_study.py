"""Two-state model, Sec. IV.B: (a) phi(sigma_p) for three distributions of Sigma of equal mean and
variance; (b) where phi = 1/2 and the loop thresholds, as beta_f, beta_j and N change."""

import numpy as np

from grains.figures import style

MARKERS = {"gaussian": "o", "uniform": "s", "lognormal": "^"}


def draw_distributions(ax, ds):
    for name in ds.distribution.values:
        phi = ds.phi.sel(distribution=name)
        ax.plot(ds.sigma_p, phi, label=f"{name}, {float(ds.sigma_half.sel(distribution=name)):.3f}")
    # short entries in the free bottom-right corner, under the latest (lognormal) rise
    ax.legend(fontsize="small", frameon=False, loc="lower right", handlelength=1.2,
              title=f"$\\phi$ = 1/2 at [{style.unit_text(style.unit_of(ds.sigma_p))}]", title_fontsize="small")
    return style.label(ax, x=ds.sigma_p, y=ds.phi)


def draw_thresholds(ax, study):
    k = np.arange(study.sizes["case"])
    labels = []
    for c in range(study.sizes["case"]):
        varied = str(study.varied.values[c])
        if varied == "N":
            labels.append(f"N = {int(study.N.values[c])}")
        elif varied == "base":
            labels.append("paper")
        else:
            base = float(study[varied].values[0])
            labels.append(f"{style.typeset_symbols(varied)} $\\times$ {float(study[varied].values[c]) / base:g}")
    ax.plot(k, study.sigma_half, "o", color="k", label="$\\phi$ = 1/2 (constant $\\sigma_p$)")
    ax.plot(k, study.sigma_up, "^", color=style.UNJAMMED, label="cycle, increasing")
    ax.plot(k, study.sigma_down, "v", color=style.JAMMED, label="cycle, decreasing")
    ax.set_xticks(k, labels, rotation=60, ha="right", fontsize="small")
    ax.set_ylabel(style.axis_text("$\\sigma_p$", style.unit_of(study.sigma_half)))
    # above the axes: the thresholds fill the whole height
    ax.legend(fontsize="x-small", frameon=False, loc="lower left", bbox_to_anchor=(0.0, 1.0), ncols=3,
              borderaxespad=0.1, handlelength=1.0, columnspacing=1.0)
    return ax


def build(parameters, distributions):
    fig, (ax_a, ax_b) = style.figure(width="page", cols=2)
    draw_distributions(ax_a, distributions)
    draw_thresholds(ax_b, parameters)
    style.panel_letters(fig, "ab")
    return fig
