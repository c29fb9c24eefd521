"""Building blocks of TC-SatMVS (paper section 2.1 and 2.3).

All tensors are (batch, channels, rows, cols) float32.  Where the paper is
silent the choice is stated in the docstring.
"""
from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn


def conv_bn_relu(cin: int, cout: int, k: int = 3, stride: int = 1, groups: int = 1) -> nn.Sequential:
    """k x k convolution (grouped when ``groups`` > 1), batch norm, ReLU."""
    return nn.Sequential(nn.Conv2d(cin, cout, k, stride, k // 2, groups=groups, bias=False),
                         nn.BatchNorm2d(cout), nn.ReLU(inplace=True))


def conv_relu(cin: int, cout: int, k: int = 3, stride: int = 1, groups: int = 1) -> nn.Sequential:
    """k x k convolution and ReLU (the regularizer has no normalisation: it runs plane by plane,
    and statistics over one plane are not those of the volume)."""
    return nn.Sequential(nn.Conv2d(cin, cout, k, stride, k // 2, groups=groups), nn.ReLU(inplace=True))


class ShuffleUp(nn.Module):
    """x2 upsampling by PixelShuffle (paper 2.1 and 2.3, instead of transposed convolution):
    a 3 x 3 convolution to 4·cout channels, then PixelShuffle(2) folds them into space."""

    def __init__(self, cin: int, cout: int, groups: int = 1) -> None:
        super().__init__()
        self.conv = nn.Conv2d(cin, 4 * cout, 3, 1, 1, groups=groups)
        self.shuffle = nn.PixelShuffle(2)

    def forward(self, x: torch.Tensor, size: tuple[int, int]) -> torch.Tensor:
        y = self.shuffle(self.conv(x))
        return y[..., : size[0], : size[1]]


class ContextualAttention(nn.Module):
    """The Contextual Transformer block (CoT, Li et al. 2021) that paper 2.1 / Figure 3 describes.

    * static context K1: a grouped k x k convolution over each pixel's neighbourhood (the keys);
    * local attention: [K1, X] (the keys concatenated with the pixel's query) → two 1 x 1
      convolutions → for every pixel and channel group, k·k weights (softmax over the window);
    * dynamic context K2: those weights applied to the values (1 x 1 convolution of X) in the
      k x k window around the pixel;
    * fusion: K1 + K2 (the paper says the weighted feature "is amalgamated with the local
      feature"; CoT's split-attention fusion is replaced by the sum, which keeps the block small).
    """

    def __init__(self, channels: int, kernel: int = 3, groups: int = 4) -> None:
        super().__init__()
        if channels % groups:
            raise ValueError(f"channels ({channels}) must be divisible by groups ({groups})")
        self.k, self.groups = kernel, groups
        self.key = conv_bn_relu(channels, channels, kernel, groups=groups)
        self.value = nn.Sequential(nn.Conv2d(channels, channels, 1, bias=False), nn.BatchNorm2d(channels))
        mid = max(channels // 2, 8)
        self.attention = nn.Sequential(
            nn.Conv2d(2 * channels, mid, 1, bias=False), nn.BatchNorm2d(mid), nn.ReLU(inplace=True),
            nn.Conv2d(mid, groups * kernel * kernel, 1))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        b, c, h, w = x.shape
        k1 = self.key(x)
        v = self.value(x)
        att = self.attention(torch.cat([k1, x], 1)).view(b, self.groups, 1, self.k * self.k, h, w)
        att = att.softmax(dim=3)
        windows = F.unfold(v, self.k, padding=self.k // 2).view(
            b, self.groups, c // self.groups, self.k * self.k, h, w)
        k2 = (att * windows).sum(3).view(b, c, h, w)
        return k1 + k2


class ConvGRUCell(nn.Module):
    """Convolutional GRU (paper 2.3) with grouped 3 x 3 convolutions.

    h' = (1 − z) ⊙ h + z ⊙ tanh(W_c [x, r ⊙ h]),  [z, r] = σ(W_g [x, h]).
    """

    def __init__(self, cin: int, hidden: int, groups: int = 1) -> None:
        super().__init__()
        self.hidden = hidden
        self.gates = nn.Conv2d(cin + hidden, 2 * hidden, 3, 1, 1, groups=groups)
        self.cand = nn.Conv2d(cin + hidden, hidden, 3, 1, 1, groups=groups)

    def forward(self, x: torch.Tensor, h: torch.Tensor | None) -> torch.Tensor:
        if h is None:
            h = x.new_zeros(x.shape[0], self.hidden, x.shape[2], x.shape[3])
        z, r = torch.sigmoid(self.gates(torch.cat([x, h], 1))).chunk(2, 1)
        c = torch.tanh(self.cand(torch.cat([x, r * h], 1)))
        return z * (c - h) + h  # (1 − z) h + z c with a product fewer; z first: the result takes its layout
