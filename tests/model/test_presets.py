from model import ImpactModel
from model.impact import DEFAULT_SPEEDS
from model.presets import car_presets, preset_inputs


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
