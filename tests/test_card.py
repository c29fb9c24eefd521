"""The weights' card: the shipped one reads, a malformed one is named, the default rules hold."""
import json
import os

import pytest

from tcsatmvs.engine.errors import ModelError
from tcsatmvs.engine.network.card import ModelCard, card_path, read_card
from tcsatmvs.engine.network.weights import SHIPPED


def test_the_shipped_card_reads_and_names_its_weights():
    card = read_card(card_path(SHIPPED))
    assert card.weights == "tcsatmvs_synthetic.pt"
    assert card.recommended_default is False
    assert card.default_from_gsd_m is None and card.adapted_default_from_gsd_m == 0.45
    assert (card.refine_from_gsd_m, card.refine_proposal_weight, card.refine_network_weight, card.refine_weights) == \
        (0.0, 0.5, 0.25, "tcsatmvs_refine.pt")
    assert card.refine_network_from_gsd_m == 0.75
    refine = read_card(card_path(os.path.join(os.path.dirname(SHIPPED), card.refine_weights)))
    assert refine.weights == "tcsatmvs_refine.pt" and refine.refine_from_gsd_m is None


def test_the_rules():
    card = ModelCard("w.pt", default_from_gsd_m=1.0, adapted_default_from_gsd_m=0.45)
    assert [card.network_is_default(g) for g in (0.5, 0.99, 1.0, 2.1, None)] == [False, False, True, True, False]
    assert [card.network_is_default(g, adapted=True) for g in (0.4, 0.45, None)] == [False, True, False]
    assert ModelCard("w.pt", recommended_default=True).network_is_default(None)
    assert not ModelCard("w.pt").network_is_default(5.0)
    # no adapted threshold: the plain one applies to an adapted network too
    assert not ModelCard("w.pt", default_from_gsd_m=1.0).network_is_default(0.5, adapted=True)
    refine = ModelCard("w.pt", refine_from_gsd_m=0.0)
    assert [refine.refinement_is_default(g) for g in (0.3, 2.0, None)] == [True, True, False]
    assert not refine.refinement_is_default(0.5, adapted=True)  # adaptation fine-tunes the two stages
    assert not ModelCard("w.pt", refine_from_gsd_m=1.0).refinement_is_default(0.5)
    assert not ModelCard("w.pt").refinement_is_default(0.5)


def test_the_refine_rule_reads(tmp_path):
    path = tmp_path / "w.json"
    path.write_text(json.dumps({"format": "tcsatmvs-card", "version": 1, "weights": "w.pt", "default": {
        "refine": {"from_gsd_m": 0, "proposal_weight": 0.5, "weights": "w_refine.pt"}}}))
    assert read_card(str(path)) == ModelCard("w.pt", refine_from_gsd_m=0.0, refine_proposal_weight=0.5,
                                             refine_weights="w_refine.pt")
    path.write_text(json.dumps({"format": "tcsatmvs-card", "version": 1, "weights": "w.pt", "default": {
        "refine": {"from_gsd_m": 0, "proposal_weight": 0.5, "network_weight": 0.6}}}))
    with pytest.raises(ModelError, match=r"default\.refine\.network_weight must lie in \[0, 1 − proposal_weight\]"):
        read_card(str(path))


@pytest.mark.parametrize("content, message", [
    ("{", "not valid JSON"),
    ('{"format": "other"}', 'not a model card'),
    ('{"format": "tcsatmvs-card", "version": 7}', "model card version 7"),
    ('{"format": "tcsatmvs-card", "version": 1, "default": []}', '"default" must be an object'),
    ('{"format": "tcsatmvs-card", "version": 1, "default": {"recommended": "yes"}}', "default.recommended"),
    ('{"format": "tcsatmvs-card", "version": 1, "default": {"from_gsd_m": -1}}', "default.from_gsd_m"),
    ('{"format": "tcsatmvs-card", "version": 1, "default": {"adapted_from_gsd_m": true}}',
     "default.adapted_from_gsd_m"),
    ('{"format": "tcsatmvs-card", "version": 1, "default": {"refine": 1}}', "default.refine must be an object"),
    ('{"format": "tcsatmvs-card", "version": 1, "default": {"refine": {}}}', "default.refine.from_gsd_m is missing"),
    ('{"format": "tcsatmvs-card", "version": 1, "default": {"refine": {"from_gsd_m": -1}}}',
     "default.refine.from_gsd_m must be a number of metres ≥ 0"),
    ('{"format": "tcsatmvs-card", "version": 1, "default": {"refine": {"from_gsd_m": 0, "proposal_weight": 2}}}',
     r"default.refine.proposal_weight must lie in \[0, 1\]"),
    ('{"format": "tcsatmvs-card", "version": 1, "default": {"refine": {"from_gsd_m": 0, "weights": "../x.pt"}}}',
     "default.refine.weights must be a .pt file name beside the card"),
])
def test_a_malformed_card_is_named(tmp_path, content, message):
    path = tmp_path / "w.json"
    path.write_text(content)
    with pytest.raises(ModelError, match=f"w.json: .*{message}"):
        read_card(str(path))
    with pytest.raises(ModelError, match="cannot read the model card"):
        read_card(str(tmp_path / "absent.json"))


def test_a_minimal_card_has_no_rule(tmp_path):
    path = tmp_path / "w.json"
    path.write_text(json.dumps({"format": "tcsatmvs-card", "version": 1, "weights": "w.pt"}))
    assert read_card(str(path)) == ModelCard("w.pt")
