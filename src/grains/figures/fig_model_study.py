"""Two-state model, Sec. IV.B: (a) phi(sigma_p) for three distributions of Sigma of equal mean and
variance; (b) where phi = 1/2 and the loop thresholds, as beta_f, beta_j and N change."""

import numpy as np

from grains.figures import style

MARKERS = {"gaussian": "o", "uniform": "s", "lognormal": "^"}


def draw_distributions(ax, ds):
    for name in ds.distribution.values:
        phi = ds.phi.sel(distribution=name)
        ax.plot(ds.sigma_p, phi, label=f"{name}: phi = 1/2 at {float(ds.sigma_half.sel(distribution=name)):.3f}")
    ax.legend(fontsize="small", frameon=False)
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
            labels.append(f"{varied} x {float(study[varied].values[c]) / base:g}")
    ax.plot(k, study.sigma_half, "o", color="k", label="phi = 1/2 (constant sigma_p)")
    ax.plot(k, study.sigma_up, "^", color=style.UNJAMMED, label="cycle, increasing")
    ax.plot(k, study.sigma_down, "v", color=style.JAMMED, label="cycle, decreasing")
    ax.set_xticks(k, labels, rotation=60, ha="right", fontsize="small")
    ax.set_ylabel(style.axis_text("$\\sigma_p$", style.unit_of(study.sigma_half)))
    ax.legend(fontsize="small", frameon=False)
    return ax


def build(parameters, distributions):
    fig, (ax_a, ax_b) = style.figure(width="page", cols=2)
    draw_distributions(ax_a, distributions)
    draw_thresholds(ax_b, parameters)
    style.panel_letters(fig, "ab")
    return fig
