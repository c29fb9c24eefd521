"""Proposals for the network's stage 2: the classical matcher's heights, for training and inference.

Issue 35's "the classical matcher proposes, the network refines": GCCC's heights (SGM-aggregated
SNCC, :mod:`..matching.gccc`) become stage 2's centres (:meth:`..network.model.TCSatMVS.forward`,
``proposal``). The network cannot import the matcher (the layers), so training is given a
:data:`..network.train.Proposer` made here.
"""
from __future__ import annotations

import dataclasses
from typing import Optional

import numpy as np

from ..matching import GCCCParams, gccc_height_map
from ..matching.gccc import PROPOSAL_PAIR_COMBINATION, PROPOSAL_WINDOW_GROUND_M


def proposal_params(params: Optional[GCCCParams] = None) -> GCCCParams:
    """GCCC's parameters for a proposal: the run's, with the window from the GSD spanning
    PROPOSAL_WINDOW_GROUND_M (the window stage 2 was trained on) unless the run sets a window or
    its extent, and the views combined by PROPOSAL_PAIR_COMBINATION unless the run sets one."""
    params = params or GCCCParams()
    if params.window is None and params.window_ground_m is None:
        params = dataclasses.replace(params, window_ground_m=PROPOSAL_WINDOW_GROUND_M)
    if params.pair_combination is None:
        params = dataclasses.replace(params, pair_combination=PROPOSAL_PAIR_COMBINATION)
    return params


def gccc_proposal(ref_img: np.ndarray, ref_rpc, src_imgs, src_rpcs, heights: tuple[float, float],
                  device: str = "cpu", params: Optional[GCCCParams] = None) -> np.ndarray:
    """GCCC's (rows, cols) heights of the reference window (metres, NaN where its SNCC is below its
    threshold) over ``heights``: the proposal of one tile or training sample (``proposal_params``).
    RPC convention."""
    h, _ = gccc_height_map(ref_img, ref_rpc, src_imgs, src_rpcs, tuple(heights), proposal_params(params), device)
    return h


def gccc_proposer(params: Optional[GCCCParams] = None, device: str = "cpu"):
    """A :data:`..network.train.Proposer`: GCCC's (H, W) heights (metres, NaN where its SNCC is below
    its threshold) of a training sample's reference, from its views as tensors (standardised: SNCC
    does not see the gain and offset) and their RPCs, over the sample's height range."""
    def propose(views, rpcs, heights) -> np.ndarray:
        imgs = [v[0, 0].detach().cpu().numpy().astype(np.float32) for v in views]
        return gccc_proposal(imgs[0], rpcs[0], imgs[1:], rpcs[1:], heights, device, params)

    return propose
