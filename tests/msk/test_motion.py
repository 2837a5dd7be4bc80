import numpy as np
import pytest

from msk import WORLD_FROM_OPENSIM, GroundReaction, Motion, MotionFormatError, UnknownCoordinateError


def _motion(n=5, **kw):
    args = dict(time=np.linspace(0, 1, n), coordinate_names=("hip_flexion_r",), coordinates=np.zeros((n, 1)),
                pelvis_position=np.zeros((n, 3)), pelvis_rotation=np.tile(np.eye(3), (n, 1, 1)))
    args.update(kw)
    return Motion(**args)


def test_world_from_opensim_is_a_rotation_mapping_up_to_z():
    assert np.allclose(WORLD_FROM_OPENSIM @ WORLD_FROM_OPENSIM.T, np.eye(3))
    assert np.isclose(np.linalg.det(WORLD_FROM_OPENSIM), 1.0)
    assert np.allclose(WORLD_FROM_OPENSIM @ [0, 1, 0], [0, 0, 1])  # OpenSim up -> z
    assert np.allclose(WORLD_FROM_OPENSIM @ [1, 0, 0], [0, -1, 0])  # forward -> -y (MyoLeg faces -y)


def test_non_increasing_time_names_the_frame():
    with pytest.raises(MotionFormatError, match="frame 3"):
        _motion(time=[0.0, 0.1, 0.2, 0.2, 0.3])


def test_nan_coordinates_name_the_frame():
    q = np.zeros((5, 1))
    q[2, 0] = np.nan
    with pytest.raises(MotionFormatError, match="frame 2"):
        _motion(coordinates=q)


def test_bad_rotation_is_refused():
    r = np.tile(np.eye(3), (5, 1, 1))
    r[4] *= 2
    with pytest.raises(MotionFormatError, match="frame 4"):
        _motion(pelvis_rotation=r)


def test_unknown_coordinate_lists_valid_names():
    with pytest.raises(UnknownCoordinateError, match="hip_flexion_r"):
        _motion().coordinate("hip_flexon_r")


def test_arrays_are_frozen_and_select_keeps_grf():
    g = GroundReaction("calcn_r", np.ones((5, 3)), np.zeros((5, 3)), np.zeros((5, 3)))
    m = _motion(ground_reactions=(g,))
    with pytest.raises(ValueError):
        m.coordinates[0, 0] = 1.0
    s = m.select(slice(1, 3))
    assert s.n_frames == 2 and s.ground_reaction("calcn_r").n_frames == 2
