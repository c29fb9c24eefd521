"""The TC-SatMVS Processing provider (id ``tcsatmvs``)."""
import os

from qgis.core import QgsProcessingProvider
from qgis.PyQt.QtCore import QCoreApplication
from qgis.PyQt.QtGui import QIcon

from .adjust_rpc import AdjustRpcAlgorithm
from .dsm_accuracy import DsmAccuracyAlgorithm
from .estimate_height_maps import EstimateHeightMapsAlgorithm
from .fuse_height_maps import FuseHeightMapsAlgorithm
from .monoplot import MonoplotAlgorithm
from .orthorectify import OrthorectifyAlgorithm
from .reconstruct_dsm import ReconstructDsmAlgorithm
from .rpc_footprint import RpcFootprintAlgorithm
from .rpc_project import RpcProjectAlgorithm
from .synthetic_scene import SyntheticSceneAlgorithm
from .train_model import TrainModelAlgorithm

ICON = os.path.join(os.path.dirname(os.path.dirname(__file__)), "icon.png")


class TCSatMVSProvider(QgsProcessingProvider):
    def loadAlgorithms(self):  # noqa: N802 (QGIS API name)
        for alg in (RpcFootprintAlgorithm(), RpcProjectAlgorithm(), AdjustRpcAlgorithm(), SyntheticSceneAlgorithm(),
                    DsmAccuracyAlgorithm(), ReconstructDsmAlgorithm(), EstimateHeightMapsAlgorithm(),
                    FuseHeightMapsAlgorithm(), TrainModelAlgorithm(), OrthorectifyAlgorithm(), MonoplotAlgorithm()):
            self.addAlgorithm(alg)

    def id(self):
        return "tcsatmvs"

    def name(self):
        return QCoreApplication.translate("TCSatMVS", "TC-SatMVS")

    def longName(self):  # noqa: N802
        return self.name()

    def icon(self):
        return QIcon(ICON)
