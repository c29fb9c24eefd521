"""tcsatmvs:trainmodel — train the TC-SatMVS network on a WHU-TLC-format folder."""
from qgis.core import (
    QgsProcessing,
    QgsProcessingException,
    QgsProcessingOutputFile,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFile,
    QgsProcessingParameterFolderDestination,
    QgsProcessingParameterMultipleLayers,
    QgsProcessingParameterNumber,
)

from .base import BaseAlgorithm, require_torch
from .view_parameters import DEVICES, layer_paths, optional_number


class TrainModelAlgorithm(BaseAlgorithm):
    NAME = "trainmodel"
    LABEL = "Train TC-SatMVS network"
    GROUP = "Network"
    GROUP_ID = "network"
    HELP = (
        "Trains the TC-SatMVS network on a folder in the WHU-TLC layout (train/ and, for validation, "
        "test/) with the paper's recipe: RMSprop, learning rate 1e-3 halved after epochs 6, 8 and 12, "
        "batch 1. Every epoch is validated and logged (log.csv, log.json, curves.png); best.pt and "
        "last.pt are weights for the network parameter of the DSM algorithms, and checkpoint.pt lets "
        "a canceled run resume. Real views of your own, with their height range, can be added "
        "self-supervised (no reference DSM needed) to adapt the network to real imagery. Needs "
        "PyTorch; uses a CUDA GPU when there is one."
    )

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS API name)
        self.add(QgsProcessingParameterFile(
            "DATA", self.tr("Training data (WHU-TLC-format folder)"), QgsProcessingParameterFile.Folder), self.tr(
            "A folder with train/ (and test/) in the WHU-TLC layout: image/, rpc/ and height/ per view; "
            "'Synthetic multi-view scene' and scripts/make_training_set.py make one."))
        self.add(QgsProcessingParameterNumber(
            "EPOCHS", self.tr("Epochs"), QgsProcessingParameterNumber.Integer, 25, minValue=1), self.tr(
            "Passes over the training split (25 in the paper)."))
        self.add(QgsProcessingParameterNumber(
            "LEARNING_RATE", self.tr("Learning rate"), QgsProcessingParameterNumber.Double, 1e-3,
            minValue=1e-7, maxValue=1.0), self.tr(
            "RMSprop's starting rate, halved after epochs 6, 8 and 12."), advanced=True)
        self.add(QgsProcessingParameterNumber(
            "ITERATIONS", self.tr("Iterations per epoch (0 = all samples)"),
            QgsProcessingParameterNumber.Integer, 0, minValue=0), self.tr(
            "Samples per epoch; 0: the whole training split."))
        self.add(QgsProcessingParameterNumber(
            "CROP_ROWS", self.tr("Crop rows (0 = whole sample)"), QgsProcessingParameterNumber.Integer, 0,
            minValue=0), self.tr(
            "Rows of a random reference window cut from each sample; 0: the whole sample (128 x 256 "
            "windows make training on a CPU practical)."))
        self.add(QgsProcessingParameterNumber(
            "CROP_COLS", self.tr("Crop columns (0 = whole sample)"), QgsProcessingParameterNumber.Integer, 0,
            minValue=0), self.tr("Columns of that window; 0: the whole sample."))
        self.add(QgsProcessingParameterNumber(
            "VAL_SAMPLES", self.tr("Validation samples per epoch (0 = all)"),
            QgsProcessingParameterNumber.Integer, 0, minValue=0), self.tr(
            "Test samples validated each epoch, spread through the split; 0: all."), advanced=True)
        self.add(QgsProcessingParameterNumber(
            "SEED", self.tr("Random seed"), QgsProcessingParameterNumber.Integer, 0), self.tr(
            "Seeds every random draw: the same seed and data train the same way."), advanced=True)
        self.add(QgsProcessingParameterEnum(
            "DEVICE", self.tr("Device"), [self.tr(d) for d in DEVICES], defaultValue=0), self.tr(
            "auto: a CUDA GPU when PyTorch sees one, else the CPU."), advanced=True)
        self.add(QgsProcessingParameterFile(
            "INIT_WEIGHTS", self.tr("Start from weights (fine-tuning)"),
            QgsProcessingParameterFile.File, extension="pt", optional=True), self.tr(
            "Fine-tune these weights (.pt, the shipped ones or your own) instead of starting from random ones."))
        self.add(QgsProcessingParameterMultipleLayers(
            "REAL_VIEWS", self.tr("Real views of one scene, unlabelled (self-supervised)"),
            QgsProcessing.TypeRaster, optional=True), self.tr(
            "Two or more images of one scene of your own, with RPCs and no reference DSM: every iteration "
            "adds a window of them, judged by how well the sources warped at the predicted heights match "
            "the reference."))
        self.add(QgsProcessingParameterNumber(
            "REAL_HEIGHT_MIN", self.tr("Real views: minimum height (m)"), QgsProcessingParameterNumber.Double,
            optional=True), self.tr(
            "The lowest surface height of the real scene, metres above the ellipsoid (required with real views)."))
        self.add(QgsProcessingParameterNumber(
            "REAL_HEIGHT_MAX", self.tr("Real views: maximum height (m)"), QgsProcessingParameterNumber.Double,
            optional=True), self.tr(
            "The highest surface height of the real scene, metres above the ellipsoid (required with real views)."))
        self.add(QgsProcessingParameterNumber(
            "SELFSUP_WEIGHT", self.tr("Real-view loss weight"), QgsProcessingParameterNumber.Double, 5.0,
            minValue=1e-6), self.tr("The weight of the real views' photometric loss beside the labelled loss."),
            advanced=True)
        self.add(QgsProcessingParameterBoolean(
            "RESUME", self.tr("Resume from the output folder's checkpoint"), True), self.tr(
            "Continue from checkpoint.pt in the output folder when there is one."))
        self.add(QgsProcessingParameterFolderDestination("OUTPUT_FOLDER", self.tr("Training run folder")), self.tr(
            "Logs, checkpoints and weights (best.pt, last.pt)."))
        self.addOutput(QgsProcessingOutputFile("WEIGHTS", self.tr("Best weights")))
        self.addOutput(QgsProcessingOutputFile("LOG", self.tr("Training log (CSV)")))

    def process(self, parameters, context, feedback):
        require_torch(self.tr)
        from ..engine.network.train import TrainConfig, train

        def number(name):
            v = self.parameterAsInt(parameters, name, context)
            return v or None

        rows, cols = number("CROP_ROWS"), number("CROP_COLS")
        if (rows is None) != (cols is None):
            raise QgsProcessingException(self.tr("Give both crop rows and crop columns, or neither"))
        real_paths = layer_paths(self, parameters, "REAL_VIEWS", context)
        real = ()
        if real_paths:
            lo, hi = (optional_number(self, parameters, n, context) for n in ("REAL_HEIGHT_MIN", "REAL_HEIGHT_MAX"))
            if lo is None or hi is None:
                raise QgsProcessingException(self.tr(
                    "Real views need their height range: give both the minimum and the maximum height"))
            real = ((tuple(real_paths), (lo, hi)),)
        cfg = TrainConfig(
            data_root=self.parameterAsFile(parameters, "DATA", context),
            out_dir=self.parameterAsString(parameters, "OUTPUT_FOLDER", context),
            epochs=self.parameterAsInt(parameters, "EPOCHS", context),
            lr=self.parameterAsDouble(parameters, "LEARNING_RATE", context),
            iterations=number("ITERATIONS"), crop_hw=(rows, cols) if rows else None,
            val_samples=number("VAL_SAMPLES"), seed=self.parameterAsInt(parameters, "SEED", context),
            device=DEVICES[self.parameterAsEnum(parameters, "DEVICE", context)],
            resume=self.parameterAsBool(parameters, "RESUME", context),
            init_weights=self.parameterAsFile(parameters, "INIT_WEIGHTS", context) or None,
            real_scenes=real, selfsup_weight=self.parameterAsDouble(parameters, "SELFSUP_WEIGHT", context))

        progress = self.reporter(feedback)

        s = self.run_engine(lambda: train(cfg, progress, feedback.isCanceled))
        for row in s["log"]:
            feedback.pushInfo(self.tr("epoch {}: loss {:.3f}, validation MAE {}").format(
                row["epoch"], row["train_loss"],
                "{:.2f} m".format(row["val_mae"]) if "val_mae" in row else "-"))
        if s["canceled"]:
            feedback.pushInfo(self.tr("Canceled: the checkpoint of the last finished epoch is kept"))
        return {"OUTPUT_FOLDER": cfg.out_dir, "WEIGHTS": s["files"]["best"], "LOG": s["files"]["log_csv"]}
