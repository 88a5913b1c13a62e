"""Export of saved states to extended XYZ (OVITO) and legacy VTK (ParaView)."""

import numpy as np
import pytest
import xarray as xr

from grains import export, io
from grains.dem.state import GrainState
from grains.errors import ConfigError


@pytest.fixture
def state_ds():
    """Three grains, grains 0-1 and 1-2 in contact: coordination 1, 2, 1."""
    s = GrainState.at_rest([[0, 0, 0.5], [0, 0, 1.45], [0, 0, 2.4]], [0.5, 0.5, 0.5], t=3.25)
    s.v[:] = [[0.1, 0, 0], [0, 0.2, 0], [0, 0, -0.3]]
    s.contact_i, s.contact_j = np.array([0, 1]), np.array([1, 2])
    s.contact_xi, s.contact_force = np.zeros((2, 3)), np.zeros((2, 3))
    ds = s.to_dataset()
    ds.attrs["params"] = io.canonical_json({"dem": {"box": {"L_x": 4.0, "L_y": 4.0, "L_z": 8.0}}})
    return ds


def test_xyz_round_trip_keeps_positions_radii_velocities_and_contacts(state_ds, tmp_path):
    path = export.export(state_ds, tmp_path / "s.xyz")
    back = export.read_xyz(path)
    np.testing.assert_allclose(back["x"], state_ds.x.values, rtol=0, atol=1e-9)  # 10 significant digits
    np.testing.assert_allclose(back["radius"], 0.5)
    np.testing.assert_allclose(back["v"], state_ds.v.values, atol=1e-7)
    assert back["Z"].tolist() == [1, 2, 1]
    assert 'Lattice="4 0 0 0 4 0 0 0 8"' in back["header"] and "Time=3.25" in back["header"]


def test_vtk_has_points_vertices_and_point_data(state_ds, tmp_path):
    text = export.export(state_ds, tmp_path / "s.vtk").read_text().splitlines()
    assert text[0] == "# vtk DataFile Version 3.0" and "DATASET POLYDATA" in text
    assert "POINTS 3 double" in text and "VERTICES 3 6" in text and "POINT_DATA 3" in text
    i = text.index("SCALARS coordination int 1")
    assert text[i + 2: i + 5] == ["1", "2", "1"]


def test_rest_state_of_a_series_needs_a_valid_pulse(tmp_path):
    rest = xr.Dataset({"x_rest": (("pulse", "grain", "component"), np.ones((2, 1, 3))),
                       "v_rest": (("pulse", "grain", "component"), np.zeros((2, 1, 3))),
                       "Z": (("pulse", "grain"), np.array([[3], [4]])), "radius": ("grain", [0.5])},
                      coords={"pulse": [1, 2]})
    assert export.read_xyz(export.export(rest, tmp_path / "r.xyz", pulse=2))["Z"].tolist() == [4]
    with pytest.raises(ConfigError, match="pulse = 3"):
        export.export(rest, tmp_path / "r.xyz", pulse=3)
    with pytest.raises(ConfigError, match="give pulse"):
        export.export(rest, tmp_path / "r.xyz")
    with pytest.raises(ConfigError, match="suffix"):
        export.export(rest, tmp_path / "r.pdb", pulse=1)
