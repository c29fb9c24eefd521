"""Progress and cancellation through nested stages, as ``QgsProcessingMultiStepFeedback`` does.

A long computation gets one :class:`Progress`; each stage takes a sub-range of it
(:meth:`Progress.sub`) and reports fractions of its own work in [0, 1], which land in the
parent's range. Cancellation is asked through the same object (:meth:`Progress.check` raises
``InterruptedError``), so a stage needs one argument for both.
"""
from __future__ import annotations

from typing import Callable, Optional

ReportFn = Callable[[float, str], None]
CanceledFn = Callable[[], bool]


class Progress:
    """Reports ``fraction`` of this stage as ``start + fraction · (end − start)`` of the whole.

    Args:
        report: ``report(fraction of the whole in [0, 1], message)``, or None.
        is_canceled: ``is_canceled() → bool``, or None (never canceled).
        start, end: this stage's range within the whole.
        label: the message of a report that gives none.
    """

    def __init__(self, report: Optional[ReportFn] = None, is_canceled: Optional[CanceledFn] = None,
                 start: float = 0.0, end: float = 1.0, label: str = "") -> None:
        self._report = report
        self._is_canceled = is_canceled
        self.start, self.end, self.label = float(start), float(end), label

    @classmethod
    def of(cls, progress: "Optional[Progress | ReportFn]" = None,
           is_canceled: Optional[CanceledFn] = None) -> "Progress":
        """A :class:`Progress` from what a public function was given: one already, or the
        ``progress(fraction, message)`` and ``is_canceled()`` callbacks (either may be None)."""
        if isinstance(progress, Progress):
            if is_canceled is None:
                return progress
            return cls(progress, is_canceled)
        return cls(progress, is_canceled)

    def __call__(self, fraction: float, message: Optional[str] = None) -> None:
        if self._report is not None:
            f = min(1.0, max(0.0, float(fraction)))
            self._report(self.start + f * (self.end - self.start), self.label if message is None else message)

    def sub(self, start: float, end: float, label: Optional[str] = None) -> "Progress":
        """The stage that covers [start, end] of this one (fractions of this stage)."""
        span = self.end - self.start
        child = Progress(self._report, self._is_canceled, self.start + start * span,
                         self.start + end * span, self.label if label is None else label)
        return child

    def canceled(self) -> bool:
        return bool(self._is_canceled is not None and self._is_canceled())

    def check(self, what: str = "canceled") -> None:
        """Raise ``InterruptedError(what)`` when the user has canceled."""
        if self.canceled():
            raise InterruptedError(what)


def time_left(seconds_done: float, done: int, total: int) -> str:
    """ "about 12 min left" from ``done`` of ``total`` equal items taking ``seconds_done`` so far
    ("" before the first is done)."""
    if done <= 0 or total <= done:
        return ""
    left = seconds_done / done * (total - done)
    if left < 90:
        return f"about {max(1, round(left))} s left"
    if left < 5400:
        return f"about {round(left / 60)} min left"
    return f"about {left / 3600:.1f} h left"


class RunLog:
    """A run's log: every new message reported through :meth:`progress` with the seconds since
    the start and the share done, forwarded to ``progress`` (the caller's)."""

    def __init__(self, progress: Progress) -> None:
        import time

        self._clock = time.perf_counter
        self.t0 = self._clock()
        self._outer = progress
        self._last: Optional[str] = None
        self.lines: list[str] = []

    def report(self, fraction: float, message: str) -> None:
        if message and message != self._last:
            self.lines.append(f"{self._clock() - self.t0:9.1f} s {100 * fraction:5.1f} %  {message}")
            self._last = message
        self._outer(fraction, message)

    def progress(self) -> Progress:
        """The :class:`Progress` a run reports through (cancellation the caller's)."""
        return Progress(self.report, self._outer.canceled)

    def text(self) -> str:
        return "\n".join(self.lines) + "\n"
