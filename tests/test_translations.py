"""Translations: every user-visible string of the algorithms is in zh_CN and fr, complete."""
import importlib.util
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
LOCALES = ("fr", "zh_CN")
#: identical in some language: names and device identifiers
SAME = {"TC-SatMVS", "DSM", "auto", "cpu", "cuda", "Points"}


def _strings():
    spec = importlib.util.spec_from_file_location("tcsatmvs_tr", ROOT / "scripts" / "translations.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod.source_strings()


def _ts(locale):
    """{source: translation} of the .ts file, unfinished entries left out."""
    from xml.etree import ElementTree

    root = ElementTree.parse(ROOT / "i18n" / f"tcsatmvs_{locale}.ts").getroot()
    out = {}
    for ctx in root.iter("context"):
        if ctx.findtext("name") != "TCSatMVS":
            continue
        for msg in ctx.iter("message"):
            tr = msg.find("translation")
            if tr.get("type") not in ("unfinished", "obsolete", "vanished") and tr.text:
                out[msg.findtext("source")] = tr.text
    return out


@pytest.mark.parametrize("locale", LOCALES)
def test_every_source_string_is_translated(qgis_app, locale):
    from qgis.PyQt.QtCore import QCoreApplication, QTranslator

    ts = _ts(locale)
    strings = _strings()
    assert [s for s in strings if s not in ts] == []
    qm = ROOT / "i18n" / f"tcsatmvs_{locale}.qm"
    translator = QTranslator()
    assert translator.load(str(qm)), qm
    QCoreApplication.installTranslator(translator)  # as the plugin does: the runtime path
    try:
        runtime = {s: QCoreApplication.translate("TCSatMVS", s) for s in strings}
    finally:
        QCoreApplication.removeTranslator(translator)
    assert [s for s in strings if runtime[s] != ts[s]] == []  # the .qm is compiled from the .ts
    for s in strings:
        t = ts[s]
        # placeholders and markup survive translation
        assert t.count("{") == s.count("{"), (locale, s)
        assert re.findall(r"</?\w+>", t) == re.findall(r"</?\w+>", s), (locale, s[:60])
        if locale == "zh_CN" and s not in SAME and not re.fullmatch(r"[A-Z0-9]+ \(m\)", s):
            assert re.search(r"[\u4e00-\u9fff]", t), (locale, s)


def test_what_the_algorithms_show_is_extracted(qgis_app):
    """Names, groups, help, parameter labels and enum options all reach the extractor."""
    from qgis.core import QgsApplication, QgsProcessingParameterEnum

    strings = set(_strings())
    provider = QgsApplication.processingRegistry().providerById("tcsatmvs")
    shown = {provider.name()}
    for alg in provider.algorithms():
        shown |= {alg.displayName(), alg.group(), alg.shortHelpString()}
        for p in alg.parameterDefinitions():
            shown.add(p.description())
            if isinstance(p, QgsProcessingParameterEnum):
                shown |= set(p.options())
        for o in alg.outputDefinitions():
            shown.add(o.description())
    templates = [re.compile(re.escape(t).replace(r"\{\}", ".+") + "$") for t in strings if "{}" in t]
    assert sorted(x for x in shown - strings if not any(p.match(x) for p in templates)) == []


def test_plugin_installs_the_translator_for_the_qgis_locale(qgis_app):
    from qgis.PyQt.QtCore import QCoreApplication, QSettings

    from tcsatmvs.plugin import TCSatMVSPlugin, translation_file

    assert translation_file("zh_CN").endswith("tcsatmvs_zh_CN.qm")
    assert translation_file("fr_FR").endswith("tcsatmvs_fr.qm")
    assert translation_file("de_DE") is None
    settings = QSettings()
    old = settings.value("locale/userLocale", "")
    settings.setValue("locale/userLocale", "fr_FR")
    try:
        plugin = TCSatMVSPlugin(None)
        assert QCoreApplication.translate("TCSatMVS", "Reconstruct DSM from views") == \
            "Reconstruire un MNS à partir des vues"
        plugin.unload()
        assert QCoreApplication.translate("TCSatMVS", "Reconstruct DSM from views") == "Reconstruct DSM from views"
    finally:
        settings.setValue("locale/userLocale", old)
