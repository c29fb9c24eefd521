"""Feature extraction (paper 2.1): grouped convolutions, contextual attention, U-Net with PixelShuffle.

Input (B, 1, H, W) standardised grey images; outputs the stage-1 features
(B, 32, ⌈H/4⌉, ⌈W/4⌉) and the stage-2 features (B, 8, H, W).  Pixel i of a
1/s map sits on full-resolution pixel s·i (stride-2 3 x 3 convolutions with
padding 1 keep pixel centres at even positions), which the RPC warping uses.
"""
from __future__ import annotations

import torch
from torch import nn

from .blocks import ContextualAttention, ShuffleUp, conv_bn_relu


class FeatureNet(nn.Module):
    """U-Net encoder (1 → 1/2 → 1/4 → 1/8) and PixelShuffle decoder (1/8 → 1/4 → 1/2 → 1)."""

    def __init__(self, coarse_channels: int = 32, fine_channels: int = 8) -> None:
        super().__init__()
        c1, c2, c4, c8 = fine_channels, 16, coarse_channels, 2 * coarse_channels
        self.enc1 = nn.Sequential(conv_bn_relu(1, c1), conv_bn_relu(c1, c1))
        self.enc2 = nn.Sequential(conv_bn_relu(c1, c2, stride=2), conv_bn_relu(c2, c2, groups=2))
        self.enc4 = nn.Sequential(conv_bn_relu(c2, c4, stride=2), conv_bn_relu(c4, c4, groups=4),
                                  ContextualAttention(c4))
        self.enc8 = nn.Sequential(conv_bn_relu(c4, c8, stride=2), conv_bn_relu(c8, c8, groups=4),
                                  ContextualAttention(c8))
        self.up4 = ShuffleUp(c8, c4)
        self.dec4 = nn.Sequential(conv_bn_relu(2 * c4, c4, groups=2), conv_bn_relu(c4, c4, groups=4))
        # "the output from the final layer convolution is input into a fusion attention network"
        self.out4 = nn.Sequential(ContextualAttention(c4), nn.Conv2d(c4, c4, 1))
        self.up2 = ShuffleUp(c4, c2)
        self.dec2 = conv_bn_relu(2 * c2, c2, groups=2)
        self.up1 = ShuffleUp(c2, c1)
        self.dec1 = conv_bn_relu(2 * c1, c1)
        self.out1 = nn.Conv2d(c1, c1, 1)

    def forward(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        e1 = self.enc1(x)
        e2 = self.enc2(e1)
        e4 = self.enc4(e2)
        e8 = self.enc8(e4)
        d4 = self.dec4(torch.cat([self.up4(e8, e4.shape[-2:]), e4], 1))
        d2 = self.dec2(torch.cat([self.up2(d4, e2.shape[-2:]), e2], 1))
        d1 = self.dec1(torch.cat([self.up1(d2, e1.shape[-2:]), e1], 1))
        return self.out4(d4), self.out1(d1)
