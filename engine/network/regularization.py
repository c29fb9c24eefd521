"""Cost-volume regularization (paper 2.3): a recurrent encoder–decoder with convolutional GRUs.

The volume is processed plane by plane along the height direction (nearest
plane first); each scale of the encoder keeps a GRU state that carries the
context of the planes already seen, so inference memory does not grow with
the number of planes.  Output: one regularised cost per plane (B, D, H, W),
softmax over D giving the probability volume.
"""
from __future__ import annotations

import torch
from torch import nn

from .blocks import ConvGRUCell, ShuffleUp, conv_relu


class RecurrentRegularizer(nn.Module):
    """Three scales (1, 1/2, 1/4 of the stage grid), GRU states of ``base``, 2·base, 4·base channels."""

    def __init__(self, cin: int, base: int = 8) -> None:
        super().__init__()
        b1, b2, b4 = base, 2 * base, 4 * base
        self.in1 = conv_relu(cin, b1)
        self.gru1 = ConvGRUCell(b1, b1)
        self.down2 = conv_relu(b1, b2, stride=2)
        self.gru2 = ConvGRUCell(b2, b2)
        self.down4 = conv_relu(b2, b4, stride=2)
        self.gru4 = ConvGRUCell(b4, b4)
        self.up2 = ShuffleUp(b4, b2, groups=2)
        self.fuse2 = conv_relu(2 * b2, b2, groups=2)
        self.up1 = ShuffleUp(b2, b1, groups=2)
        self.fuse1 = conv_relu(2 * b1, b1, groups=2)
        self.out = nn.Conv2d(b1, 1, 3, 1, 1)
        # its convolutions have 8-64 channels over whole planes: oneDNN runs them on channels-last
        # tensors without reordering each input and output (1.4 x faster a plane on the CPU); the
        # weights keep this layout when loaded (load_state_dict copies into them)
        self.to(memory_format=torch.channels_last)

    def forward(self, planes) -> torch.Tensor:
        """``planes``: an iterable of cost maps (B, cin, H, W), one per height plane (a generator
        keeps only one plane of the cost volume in memory). Returns (B, D, H, W)."""
        s1 = s2 = s4 = None
        out = []
        for cost in planes:
            x1 = self.in1(cost)
            s1 = self.gru1(x1, s1)
            s2 = self.gru2(self.down2(s1), s2)
            s4 = self.gru4(self.down4(s2), s4)
            y2 = self.fuse2(torch.cat([self.up2(s4, s2.shape[-2:]), s2], 1))
            y1 = self.fuse1(torch.cat([self.up1(y2, s1.shape[-2:]), s1], 1))
            out.append(self.out(y1))
        return torch.cat(out, 1)
