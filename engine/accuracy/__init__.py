"""DSM accuracy assessment: grid alignment, metrics, co-registration, reports."""
from .coregister import Shift, apply_shift, nuth_kaab
from .evaluate import Evaluation, EvaluationSettings, evaluate_dsm
from .metrics import KEYS, height_metrics, heightmap_metrics
from .report import write_html, write_json, write_report

__all__ = ["evaluate_dsm", "Evaluation", "EvaluationSettings", "height_metrics", "heightmap_metrics", "nuth_kaab",
           "apply_shift", "Shift", "KEYS", "write_report", "write_html", "write_json"]
