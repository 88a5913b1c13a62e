"""The measured head-on collision (grains.tradeoff.collision) against the damped spring's closed form."""

import pytest

from grains.dem.params import ContactParams
from grains.tradeoff.collision import head_on


@pytest.mark.parametrize("D", [0.8, 1.0])
def test_a_fine_step_reproduces_the_closed_form(D):
    """dt = t_c / 2000: restitution within 1e-4 and contact time within 1e-4 of the closed form."""
    contact = ContactParams()
    dt = contact.collision_time(0.5 * D**3) / 2000
    hit = head_on(contact, dt, D=D)
    assert hit["e"] == pytest.approx(contact.e, rel=1e-4)
    assert hit["t_c"] == pytest.approx(hit["t_c_exact"], rel=1e-4)


def test_the_contact_time_error_shrinks_with_the_step():
    """Velocity Verlet's phase error: t_c error at t_c/10 well above the one at t_c/100 (> x 10)."""
    contact = ContactParams()
    t_c = contact.collision_time(0.5)
    coarse, fine = (abs(head_on(contact, t_c / n)["t_c"] / t_c - 1.0) for n in (10, 100))
    assert coarse > 10 * fine


def test_elastic_frictionless_collision_conserves_energy_to_the_step_error():
    hit = head_on(ContactParams(e=1.0), 1.0e-5)
    assert hit["e"] == pytest.approx(1.0, abs=1e-5)
