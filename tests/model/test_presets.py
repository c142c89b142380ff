import pytest

from model import ImpactModel
from model.impact_model import DEFAULT_SPEEDS
from model.presets import car_presets, preset_inputs, preset_profile
from model.profile_io import shipped_profiles


def test_presets_are_valid_inputs_with_notes():
    presets = car_presets()
    assert len(presets) >= 4
    for name, preset in presets.items():
        assert preset["note"]
        model = ImpactModel(**preset_inputs(name))  # raises if out of bounds
        assert model.curves(DEFAULT_SPEEDS).impact_speed.size == DEFAULT_SPEEDS.size


def test_default_preset_is_the_model_default():
    default = ImpactModel()
    for key, value in preset_inputs("1980s saloon (paper)").items():
        assert getattr(default, key) == value


def test_each_preset_names_a_profile_with_its_bonnet():
    for name in car_presets():
        profile = shipped_profiles()[preset_profile(name)]
        inputs = preset_inputs(name)
        assert profile.bonnet_height == pytest.approx(inputs["bonnet_height"], abs=0.005)
        assert profile.nominal_angle == pytest.approx(inputs["bonnet_angle"], abs=0.1)
