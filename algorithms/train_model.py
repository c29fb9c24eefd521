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
from .view_parameters import DEVICES, optional_number


class TrainModelAlgorithm(BaseAlgorithm):
    NAME = "trainmodel"
    LABEL = "Train TC-SatMVS network"
    GROUP = "Network"
    GROUP_ID = "network"
    ANCHOR = "the-tc-satmvs-network"
    HELP = (
        "Trains the TC-SatMVS network (Zhao et al. 2024) on a folder in the WHU-TLC layout "
        "(train/ and, for validation, test/ with image/{0,1,2}, rpc/{0,1,2}, height/{0,1,2}; real "
        "WHU-TLC or the synthetic exporter's). The paper's recipe: RMSprop, learning rate 1e-3, "
        "25 epochs, halved after epochs 6, 8 and 12, batch 1, loss 0.5 L1 + 2 L2 (Eq. 10–11). "
        "Every epoch is validated (MAE, RMSE, &lt; 2.5 m, &lt; 7.5 m of the height maps) and logged to "
        "log.csv, log.json and curves.png in the output folder; best.pt and last.pt are weights for "
        "the MODEL parameter of 'Reconstruct DSM from views'; checkpoint.pt lets a run resume. "
        "<br><br><b>Iterations per epoch</b>: 0 = the whole train split. <b>Crop rows / cols</b>: "
        "a random reference window per sample (0 = the whole 384 x 768 sample; 128 x 256 makes "
        "CPU training practical). <b>Validation samples</b>: 0 = the whole test split. "
        "<b>Start from weights</b>: fine-tune a .pt file (the shipped model, or your own) instead "
        "of starting from random weights. Canceling stops after the current iteration and keeps the "
        "last epoch's checkpoint. "
        "<br><br><b>Real views (optional)</b>: two or more images of one scene of your own, with "
        "RPCs and no reference DSM, and their <b>height range</b> (required with them): every "
        "iteration then adds a window of them with a photometric loss (each source warped onto "
        "the reference at the predicted heights must look like it: SSIM and L1, both stages, "
        "edge-aware smoothness), weighted by <b>Real-view loss weight</b>, beside the labelled "
        "sample. This adapts the network to real imagery; validation still uses the labelled "
        "test split, and log.csv gains train_selfsup and val_photometric. "
        "Needs PyTorch; a CUDA GPU is used when present (DEVICE auto)."
    )

    def initAlgorithm(self, config=None):  # noqa: N802 (QGIS API name)
        self.addParameter(QgsProcessingParameterFile(
            "DATA", self.tr("Training data (WHU-TLC-format folder)"), QgsProcessingParameterFile.Folder))
        self.addParameter(QgsProcessingParameterNumber(
            "EPOCHS", self.tr("Epochs"), QgsProcessingParameterNumber.Integer, 25, minValue=1))
        self.addParameter(QgsProcessingParameterNumber(
            "LEARNING_RATE", self.tr("Learning rate"), QgsProcessingParameterNumber.Double, 1e-3,
            minValue=1e-7, maxValue=1.0))
        self.addParameter(QgsProcessingParameterNumber(
            "ITERATIONS", self.tr("Iterations per epoch (0 = all samples)"),
            QgsProcessingParameterNumber.Integer, 0, minValue=0))
        for name, label in (("CROP_ROWS", self.tr("Crop rows (0 = whole sample)")),
                            ("CROP_COLS", self.tr("Crop columns (0 = whole sample)"))):
            self.addParameter(QgsProcessingParameterNumber(
                name, label, QgsProcessingParameterNumber.Integer, 0, minValue=0))
        self.addParameter(QgsProcessingParameterNumber(
            "VAL_SAMPLES", self.tr("Validation samples per epoch (0 = all)"),
            QgsProcessingParameterNumber.Integer, 0, minValue=0))
        self.addParameter(QgsProcessingParameterNumber(
            "SEED", self.tr("Random seed"), QgsProcessingParameterNumber.Integer, 0))
        self.addParameter(QgsProcessingParameterEnum(
            "DEVICE", self.tr("Device"), [self.tr(d) for d in DEVICES], defaultValue=0))
        self.addParameter(QgsProcessingParameterFile(
            "INIT_WEIGHTS", self.tr("Start from weights (optional: fine-tuning)"),
            QgsProcessingParameterFile.File, extension="pt", optional=True))
        self.addParameter(QgsProcessingParameterMultipleLayers(
            "REAL_VIEWS", self.tr("Real views of one scene, unlabelled (optional: self-supervised)"),
            QgsProcessing.TypeRaster, optional=True))
        for name, label in (("REAL_HEIGHT_MIN", self.tr("Real views: minimum height (m)")),
                            ("REAL_HEIGHT_MAX", self.tr("Real views: maximum height (m)"))):
            self.addParameter(QgsProcessingParameterNumber(
                name, label, QgsProcessingParameterNumber.Double, optional=True))
        self.addParameter(QgsProcessingParameterNumber(
            "SELFSUP_WEIGHT", self.tr("Real-view loss weight"), QgsProcessingParameterNumber.Double, 5.0,
            minValue=1e-6))
        self.addParameter(QgsProcessingParameterBoolean(
            "RESUME", self.tr("Resume from the output folder's checkpoint"), True))
        self.addParameter(QgsProcessingParameterFolderDestination("OUTPUT_FOLDER", self.tr("Training run folder")))
        self.addOutput(QgsProcessingOutputFile("WEIGHTS", self.tr("Best weights")))
        self.addOutput(QgsProcessingOutputFile("LOG", self.tr("Training log (CSV)")))

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802
        require_torch(self.tr)
        from ..engine.network.train import TrainConfig, train

        def number(name):
            v = self.parameterAsInt(parameters, name, context)
            return v or None

        rows, cols = number("CROP_ROWS"), number("CROP_COLS")
        if (rows is None) != (cols is None):
            raise QgsProcessingException(self.tr("Give both crop rows and crop columns, or neither"))
        real_paths = [layer.source().split("|")[0] for layer in
                      self.parameterAsLayerList(parameters, "REAL_VIEWS", context)]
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
