<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR">
<context>
    <name>TCSatMVS</name>
    <message>
        <location filename="../build/i18n/strings.py" line="24"/>
        <source>RPC geometry</source>
        <translation>Géométrie RPC</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="29"/>
        <source>This algorithm needs PyTorch, which the Python of this QGIS ({}) cannot import. Install it with: {} (or run &apos;make setup&apos; in the plugin&apos;s checkout; see the README, &apos;Installing PyTorch&apos;).</source>
        <translation>Cet algorithme nécessite PyTorch, que le Python de ce QGIS ({}) ne peut pas importer. Installez-le avec : {} (ou lancez « make setup » dans le dépôt de l'extension ; voir le README, « Installing PyTorch »).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="30"/>
        <source>No raster layer given for {}</source>
        <translation>Aucune couche raster fournie pour {}</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="32"/>
        <source>Layer &apos;{}&apos;: {}</source>
        <translation>Couche « {} » : {}</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="33"/>
        <source>DSM grid (resample the reference)</source>
        <translation>Grille du MNS (rééchantillonner la référence)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="34"/>
        <source>Reference grid (resample the DSM)</source>
        <translation>Grille de la référence (rééchantillonner le MNS)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="35"/>
        <source>Ellipsoidal heights</source>
        <translation>Hauteurs ellipsoïdales</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="36"/>
        <source>EGM96 geoid heights</source>
        <translation>Altitudes au-dessus du géoïde EGM96</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="37"/>
        <source>EGM2008 geoid heights</source>
        <translation>Altitudes au-dessus du géoïde EGM2008</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="39"/>
        <source>Bilinear</source>
        <translation>Bilinéaire</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="40"/>
        <source>Average</source>
        <translation>Moyenne</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="41"/>
        <source>Maximum (matches a max-aggregated DSM)</source>
        <translation>Maximum (comme un MNS agrégé par le maximum)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="42"/>
        <source>Median</source>
        <translation>Médiane</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="51"/>
        <source>DSM accuracy report</source>
        <translation>Rapport de précision du MNS</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="52"/>
        <source>Accuracy</source>
        <translation>Précision</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="68"/>
        <source>DSM to evaluate</source>
        <translation>MNS à évaluer</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="69"/>
        <source>Reference DSM</source>
        <translation>MNS de référence</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="72"/>
        <source>Region minimum value</source>
        <translation>Valeur minimale de la région</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="73"/>
        <source>Co-register (Nuth &amp; Kääb)</source>
        <translation>Co-recaler (Nuth &amp; Kääb)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="74"/>
        <source>Evaluation grid</source>
        <translation>Grille d'évaluation</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="75"/>
        <source>Reference resampling onto the DSM grid</source>
        <translation>Rééchantillonnage de la référence sur la grille du MNS</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="76"/>
        <source>DSM heights</source>
        <translation>Hauteurs du MNS</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="77"/>
        <source>Reference heights</source>
        <translation>Hauteurs de la référence</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="79"/>
        <source>HTML report</source>
        <translation>Rapport HTML</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="80"/>
        <source>HTML files (*.html)</source>
        <translation>Fichiers HTML (*.html)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="81"/>
        <source>JSON figures</source>
        <translation>Indicateurs JSON</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="82"/>
        <source>JSON files (*.json)</source>
        <translation>Fichiers JSON (*.json)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="83"/>
        <source>Difference raster (DSM − reference)</source>
        <translation>Raster des différences (MNS − référence)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="84"/>
        <source>Both a DSM and a reference raster are needed</source>
        <translation>Il faut un MNS et un raster de référence</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="85"/>
        <source>MAE {:.3f} m, RMSE {:.3f} m, completeness {:.1f}%</source>
        <translation>MAE {:.3f} m, RMSE {:.3f} m, complétude {:.1f} %</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="355"/>
        <source>max</source>
        <translation>maximum</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="356"/>
        <source>median</source>
        <translation>médiane</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="357"/>
        <source>mean</source>
        <translation>moyenne</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="88"/>
        <source>Estimate height maps</source>
        <translation>Estimer les cartes de hauteurs</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="89"/>
        <source>DSM</source>
        <translation>MNS</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="99"/>
        <source>Fuse height maps</source>
        <translation>Fusionner les cartes de hauteurs</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="95"/>
        <source>Height maps folder</source>
        <translation>Dossier des cartes de hauteurs</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="96"/>
        <source>Height maps</source>
        <translation>Cartes de hauteurs</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="97"/>
        <source>Confidences</source>
        <translation>Confiances</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="106"/>
        <source>Height maps (with RPCs)</source>
        <translation>Cartes de hauteurs (avec RPC)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="332"/>
        <source>DSM resolution (m)</source>
        <translation>Résolution du MNS (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="109"/>
        <source>Aggregation</source>
        <translation>Agrégation</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="110"/>
        <source>Consistent with at least (other views)</source>
        <translation>Cohérent avec au moins (autres vues)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="155"/>
        <source>TC-SatMVS</source>
        <translation>TC-SatMVS</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="156"/>
        <source>Reconstruct DSM from views</source>
        <translation>Reconstruire un MNS à partir des vues</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="161"/>
        <source>Fill holes up to (cells; 0 = no interpolation)</source>
        <translation>Combler les trous jusqu'à (cellules ; 0 = pas d'interpolation)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="105"/>
        <source>Canceled: no DSM was written</source>
        <translation>Annulé : aucun MNS n'a été écrit</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="162"/>
        <source>{} points, {:.1f}% of the DSM cells valid, {} at {:.2f} m</source>
        <translation>{} points, {:.1f} % des cellules du MNS valides, {} à {:.2f} m</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="163"/>
        <source>RPC footprint</source>
        <translation>Emprise RPC</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="168"/>
        <source>Input image with RPC</source>
        <translation>Image d'entrée avec RPC</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="27"/>
        <source>RPC file (overrides the image&apos;s RPC)</source>
        <translation>Fichier RPC (remplace le RPC de l'image)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="169"/>
        <source>Height above the ellipsoid (m); default HEIGHT_OFF</source>
        <translation>Hauteur au-dessus de l'ellipsoïde (m) ; par défaut HEIGHT_OFF</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="170"/>
        <source>Footprint</source>
        <translation>Emprise</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="171"/>
        <source>Height {:.1f} m lies outside the RPC&apos;s validity range [{:.1f}, {:.1f}] m</source>
        <translation>La hauteur {:.1f} m est hors du domaine de validité du RPC [{:.1f}, {:.1f}] m</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="172"/>
        <source>Layer &apos;{}&apos;: the RPC could not be inverted along the image border at {:.1f} m</source>
        <translation>Couche « {} » : le RPC n'a pas pu être inversé le long du bord de l'image à {:.1f} m</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="173"/>
        <source>RPC project points</source>
        <translation>Projeter des points par RPC</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="174"/>
        <source>Ground to image (adds col, row, in_image)</source>
        <translation>Sol vers image (ajoute col, row, in_image)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="175"/>
        <source>Image to ground (adds lon, lat, height)</source>
        <translation>Image vers sol (ajoute lon, lat, height)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="22"/>
        <source>Pixel centre: (0, 0) is the centre of the top-left pixel (RPC)</source>
        <translation>Centre de pixel : (0, 0) est le centre du pixel en haut à gauche (RPC)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="23"/>
        <source>Pixel corner: (0, 0) is the top-left corner of the image (GDAL)</source>
        <translation>Coin de pixel : (0, 0) est le coin en haut à gauche de l'image (GDAL)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="184"/>
        <source>Points</source>
        <translation>Points</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="125"/>
        <source>Image with RPC</source>
        <translation>Image avec RPC</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="185"/>
        <source>Direction</source>
        <translation>Sens</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="186"/>
        <source>Height field (m above the ellipsoid)</source>
        <translation>Champ de hauteur (m au-dessus de l'ellipsoïde)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="187"/>
        <source>Constant height (m); default HEIGHT_OFF</source>
        <translation>Hauteur constante (m) ; par défaut HEIGHT_OFF</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="188"/>
        <source>Column field (image to ground; default geometry x)</source>
        <translation>Champ de colonne (image vers sol ; par défaut x de la géométrie)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="189"/>
        <source>Row field (image to ground; default geometry y)</source>
        <translation>Champ de ligne (image vers sol ; par défaut y de la géométrie)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="28"/>
        <source>Pixel convention</source>
        <translation>Convention de pixel</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="190"/>
        <source>Projected points</source>
        <translation>Points projetés</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="191"/>
        <source>{} point(s) had no valid image coordinates or height and have no geometry</source>
        <translation>{} point(s) sans coordonnées image ou hauteur valides n'ont pas de géométrie</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="130"/>
        <source>{}: the input has no field &apos;{}&apos;</source>
        <translation>{} : l'entrée n'a pas de champ « {} »</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="192"/>
        <source>Field &apos;{}&apos; exists in the input: writing &apos;{}&apos;</source>
        <translation>Le champ « {} » existe dans l'entrée : écriture de « {} »</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="193"/>
        <source>hills</source>
        <translation>collines</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="194"/>
        <source>mountains</source>
        <translation>montagnes</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="195"/>
        <source>urban</source>
        <translation>urbain</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="196"/>
        <source>mixed</source>
        <translation>mixte</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="199"/>
        <source>Synthetic multi-view scene</source>
        <translation>Scène multivue synthétique</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="200"/>
        <source>Data</source>
        <translation>Données</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="212"/>
        <source>Seed</source>
        <translation>Graine</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="213"/>
        <source>Width (pixels)</source>
        <translation>Largeur (pixels)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="214"/>
        <source>Height (pixels)</source>
        <translation>Hauteur (pixels)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="215"/>
        <source>Terrain</source>
        <translation>Relief</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="216"/>
        <source>Views</source>
        <translation>Vues</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="217"/>
        <source>Ground sampling distance at nadir (m)</source>
        <translation>Distance d'échantillonnage au sol au nadir (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="13"/>
        <source>Output folder</source>
        <translation>Dossier de sortie</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="220"/>
        <source>Ground-truth DSM</source>
        <translation>MNS de vérité terrain</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="211"/>
        <source>Canceled: no scene was written</source>
        <translation>Annulé : aucune scène n'a été écrite</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="222"/>
        <source>Synthetic DSM</source>
        <translation>MNS synthétique</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="223"/>
        <source>{}: pitch {:+.1f}°, roll {:+.1f}°, RPC fit RMS {:.1e} px, max {:.1e} px</source>
        <translation>{} : tangage {:+.1f}°, roulis {:+.1f}°, ajustement RPC RMS {:.1e} px, max {:.1e} px</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="225"/>
        <source>Train TC-SatMVS network</source>
        <translation>Entraîner le réseau TC-SatMVS</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="226"/>
        <source>Network</source>
        <translation>Réseau</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="244"/>
        <source>Training data (WHU-TLC-format folder)</source>
        <translation>Données d'entraînement (dossier au format WHU-TLC)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="245"/>
        <source>Epochs</source>
        <translation>Époques</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="246"/>
        <source>Learning rate</source>
        <translation>Taux d'apprentissage</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="247"/>
        <source>Iterations per epoch (0 = all samples)</source>
        <translation>Itérations par époque (0 = tous les échantillons)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="248"/>
        <source>Crop rows (0 = whole sample)</source>
        <translation>Lignes de recadrage (0 = tout l'échantillon)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="249"/>
        <source>Crop columns (0 = whole sample)</source>
        <translation>Colonnes de recadrage (0 = tout l'échantillon)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="250"/>
        <source>Validation samples per epoch (0 = all)</source>
        <translation>Échantillons de validation par époque (0 = tous)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="251"/>
        <source>Random seed</source>
        <translation>Graine aléatoire</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="252"/>
        <source>Device</source>
        <translation>Périphérique</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="258"/>
        <source>Resume from the output folder&apos;s checkpoint</source>
        <translation>Reprendre depuis le point de reprise du dossier de sortie</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="259"/>
        <source>Training run folder</source>
        <translation>Dossier de l'entraînement</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="260"/>
        <source>Best weights</source>
        <translation>Meilleurs poids</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="261"/>
        <source>Training log (CSV)</source>
        <translation>Journal d'entraînement (CSV)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="262"/>
        <source>Give both crop rows and crop columns, or neither</source>
        <translation>Donnez à la fois les lignes et les colonnes de recadrage, ou aucune des deux</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="263"/>
        <source>Canceled: the checkpoint of the last finished epoch is kept</source>
        <translation>Annulé : le point de reprise de la dernière époque terminée est conservé</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="265"/>
        <source>epoch {}: loss {:.3f}, validation MAE {}</source>
        <translation>époque {} : perte {:.3f}, MAE de validation {}</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="266"/>
        <source>GCCC (classical, no weights)</source>
        <translation>GCCC (classique, sans poids)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="267"/>
        <source>TC-SatMVS (network)</source>
        <translation>TC-SatMVS (réseau)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="270"/>
        <source>auto</source>
        <translation>auto</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="271"/>
        <source>cpu</source>
        <translation>cpu</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="272"/>
        <source>cuda</source>
        <translation>cuda</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="309"/>
        <source>Views (rasters with RPCs)</source>
        <translation>Vues (rasters avec RPC)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="320"/>
        <source>Matcher</source>
        <translation>Apparieur</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="322"/>
        <source>Minimum height (m)</source>
        <translation>Hauteur minimale (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="323"/>
        <source>Maximum height (m)</source>
        <translation>Hauteur maximale (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="78"/>
        <source>Maximum memory (GB)</source>
        <translation>Mémoire maximale (Go)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="346"/>
        <source>At least two views are needed, got {}</source>
        <translation>Il faut au moins deux vues, {} fournie(s)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="43"/>
        <source>MAE (m)</source>
        <translation>MAE (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="44"/>
        <source>RMSE (m)</source>
        <translation>RMSE (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="45"/>
        <source>Share within 2.5 m (0-1)</source>
        <translation>Part à moins de 2,5 m (0-1)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="46"/>
        <source>Share within 7.5 m (0-1)</source>
        <translation>Part à moins de 7,5 m (0-1)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="47"/>
        <source>Completeness (0-1)</source>
        <translation>Complétude (0-1)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="48"/>
        <source>Bias (m)</source>
        <translation>Biais (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="49"/>
        <source>NMAD (m)</source>
        <translation>NMAD (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="50"/>
        <source>LE90 (m)</source>
        <translation>LE90 (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="86"/>
        <source>{}, co-registered</source>
        <translation>{}, après co-recalage</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="87"/>
        <source>Shift {} (m)</source>
        <translation>Décalage {} (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="94"/>
        <source>Canceled: no height map was written</source>
        <translation>Annulé : aucune carte de hauteurs n'a été écrite</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="255"/>
        <source>Real views: minimum height (m)</source>
        <translation>Vues réelles : hauteur minimale (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="256"/>
        <source>Real views: maximum height (m)</source>
        <translation>Vues réelles : hauteur maximale (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="257"/>
        <source>Real-view loss weight</source>
        <translation>Poids de la perte des vues réelles</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="264"/>
        <source>Real views need their height range: give both the minimum and the maximum height</source>
        <translation>Les vues réelles exigent leur intervalle de hauteurs : donnez la hauteur minimale et la hauteur maximale</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="268"/>
        <source>Automatic (the better matcher for the views&apos; ground sampling distance)</source>
        <translation>Automatique (le meilleur apparieur pour le GSD des vues)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="327"/>
        <source>Adapt the network to these views first (iterations; 0 = no)</source>
        <translation>Adapter d'abord le réseau à ces vues (itérations ; 0 = non)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="328"/>
        <source>Adapted network weights</source>
        <translation>Poids du réseau adapté</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="329"/>
        <source>Network weights (*.pt)</source>
        <translation>Poids du réseau (*.pt)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="98"/>
        <source>Height σ (TC-SatMVS)</source>
        <translation>σ de hauteur (TC-SatMVS)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="53"/>
        <source>Compares a DSM with a reference surface (LiDAR, a national DEM, another pipeline's DSM) on the cells valid in both; differences are DSM minus reference, in metres. Figures: MAE, RMSE, shares within 2.5 and 7.5 m, completeness (as Zhao et al. 2024), bias, median, NMAD, LE90, per class and per slope. By default the DSM is first co-registered to the reference (Nuth &amp; Kääb 2011); the shift is reported and the raw figures are kept. &lt;b&gt;Outputs&lt;/b&gt;: an HTML report with plots, a JSON file, an optional difference raster, and the main figures as outputs for models. Heights are ellipsoidal unless flagged EGM96 or EGM2008.</source>
        <translation>Compare un MNS à une surface de référence (LiDAR, MNT national, MNS d'une autre chaîne) sur les cellules valides dans les deux ; les écarts sont MNS moins référence, en mètres. Indicateurs : MAE, RMSE, parts à moins de 2,5 et 7,5 m, complétude (comme Zhao et al. 2024), biais, médiane, NMAD, LE90, par classe et par pente. Par défaut, le MNS est d'abord recalé sur la référence (Nuth &amp; Kääb 2011) ; le décalage est indiqué et les indicateurs bruts sont conservés. &lt;b&gt;Sorties&lt;/b&gt; : un rapport HTML avec graphiques, un fichier JSON, un raster des écarts facultatif et les principaux indicateurs comme sorties pour les modèles. Les hauteurs sont ellipsoïdales sauf si elles sont déclarées EGM96 ou EGM2008.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="55"/>
        <source>The DSM to judge, in any CRS and cell size.</source>
        <translation>Le MNS à évaluer, dans tout SCR et toute taille de cellule.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="56"/>
        <source>The surface taken as true, in any CRS and cell size.</source>
        <translation>La surface tenue pour vraie, dans tout SCR et toute taille de cellule.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="57"/>
        <source>Integer classes (&gt; 0) reported separately: a land-cover raster, or a synthetic scene&apos;s classes.tif.</source>
        <translation>Classes entières (&gt; 0) rapportées séparément : un raster d'occupation du sol, ou le classes.tif d'une scène synthétique.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="58"/>
        <source>Evaluate only where this raster is at least the region minimum: an area of interest, or a synthetic scene&apos;s coverage.tif (3 = seen by all three views).</source>
        <translation>N'évaluer que là où ce raster atteint au moins le minimum de la région : une zone d'intérêt, ou le coverage.tif d'une scène synthétique (3 = vu par les trois vues).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="59"/>
        <source>Cells of the region raster below this value are left out.</source>
        <translation>Les cellules du raster de région inférieures à cette valeur sont exclues.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="60"/>
        <source>Shift the DSM onto the reference (Nuth &amp; Kääb 2011) before the co-registered figures; the raw figures are always reported.</source>
        <translation>Décaler le MNS sur la référence (Nuth &amp; Kääb 2011) avant les indicateurs recalés ; les indicateurs bruts sont toujours donnés.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="61"/>
        <source>Resample the reference onto the DSM&apos;s grid (the default) or the DSM onto the reference&apos;s.</source>
        <translation>Rééchantillonner la référence sur la grille du MNS (par défaut) ou le MNS sur celle de la référence.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="62"/>
        <source>Bilinear for a reference of a similar cell size; average, maximum or median for a much finer one (maximum matches a DSM rasterized with the maximum per cell).</source>
        <translation>Bilinéaire pour une référence de taille de cellule semblable ; moyenne, maximum ou médiane pour une référence bien plus fine (le maximum correspond à un MNS rastérisé avec le maximum par cellule).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="64"/>
        <source>A self-contained page: the figures raw and co-registered, per class and slope, a difference map, a histogram, hillshades and the error against slope.</source>
        <translation>Une page autonome : les indicateurs bruts et recalés, par classe et par pente, une carte des écarts, un histogramme, des ombrages et l'erreur en fonction de la pente.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="65"/>
        <source>Every figure under stable keys (shares as fractions 0–1; null where nothing was compared).</source>
        <translation>Chaque indicateur sous des clés stables (parts en fractions 0–1 ; null là où rien n'a été comparé).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="66"/>
        <source>DSM minus reference on the evaluation grid (float32, nodata −9999).</source>
        <translation>MNS moins référence sur la grille d'évaluation (float32, nodata −9999).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="90"/>
        <source>The first half of 'Reconstruct DSM from views': every view serves as reference in turn and gets a height map (metres above the ellipsoid, image geometry, the view's RPC attached) and a confidence raster, and with TC-SatMVS a σ raster (the spread of its height estimate, metres). Inspect or edit them, then run 'Fuse height maps'; the folder's heightmaps.json records the matcher and its confidence threshold, which 'Fuse height maps' reads. Parameters as in 'Reconstruct DSM from views'. Needs PyTorch.</source>
        <translation>La première moitié de « Reconstruire un MNS à partir des vues » : chaque vue sert tour à tour de référence et reçoit une carte de hauteurs (mètres au-dessus de l'ellipsoïde, géométrie image, RPC de la vue jointe) et un raster de confiance, et avec TC-SatMVS un raster σ (la dispersion de son estimation de hauteur, en mètres). Examinez-les ou modifiez-les, puis lancez « Fusionner les cartes de hauteurs » ; le heightmaps.json du dossier consigne l'apparieur et son seuil de confiance, que « Fusionner les cartes de hauteurs » relit. Paramètres comme dans « Reconstruire un MNS à partir des vues ». Nécessite PyTorch.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="93"/>
        <source>A folder for each view's height, confidence and σ rasters and heightmaps.json.</source>
        <translation>Un dossier pour les rasters de hauteur, de confiance et σ de chaque vue et heightmaps.json.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="101"/>
        <source>Each view&apos;s height raster in image geometry, carrying its view&apos;s RPC.</source>
        <translation>Le raster de hauteurs de chaque vue en géométrie image, portant la RPC de sa vue.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="102"/>
        <source>The matcher&apos;s confidence rasters in the order of the height maps; without them every pixel has confidence 1.</source>
        <translation>Les rasters de confiance de l'apparieur dans l'ordre des cartes de hauteurs ; sans eux, chaque pixel a une confiance de 1.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="103"/>
        <source>TC-SatMVS's σ rasters in the order of the height maps; default those heightmaps.json lists for these very maps.</source>
        <translation>Les rasters σ de TC-SatMVS dans l'ordre des cartes de hauteurs ; par défaut ceux que heightmaps.json indique pour ces cartes mêmes.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="112"/>
        <source>How many other views a pixel&apos;s height must agree with (round trip within {} px, heights within {} m).</source>
        <translation>Avec combien d'autres vues la hauteur d'un pixel doit concorder (aller-retour à moins de {} px, hauteurs à moins de {} m).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="159"/>
        <source>Interpolate nodata cells up to this many cells from valid ones; 0 leaves them empty.</source>
        <translation>Interpoler les cellules nodata jusqu'à ce nombre de cellules des cellules valides ; 0 les laisse vides.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="160"/>
        <source>A folder for each view's height, confidence, σ and fused rasters (image geometry, the view's RPC attached).</source>
        <translation>Un dossier pour les rasters de hauteur, de confiance, σ et fusionnés de chaque vue (géométrie image, RPC de la vue jointe).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="164"/>
        <source>The outline of an image on the ground: its outer pixel corners localized through the image's RPC camera model at one height above the WGS84 ellipsoid (default the RPC's HEIGHT_OFF; a warning says when the height lies outside the RPC's validity range). &lt;b&gt;Input&lt;/b&gt;: a raster with an RPC, or another RPC file that overrides it. &lt;b&gt;Output&lt;/b&gt;: one polygon in EPSG:4326 with the file name, the height and the viewing angles at the image centre (zenith 0° = nadir; azimuth towards the satellite, clockwise from north).</source>
        <translation>Le contour d'une image au sol : ses coins de pixels extérieurs localisés par le modèle de caméra RPC de l'image à une hauteur au-dessus de l'ellipsoïde WGS84 (par défaut le HEIGHT_OFF de la RPC ; un avertissement signale une hauteur hors du domaine de validité de la RPC). &lt;b&gt;Entrée&lt;/b&gt; : un raster avec une RPC, ou un autre fichier RPC qui la remplace. &lt;b&gt;Sortie&lt;/b&gt; : un polygone en EPSG:4326 avec le nom du fichier, la hauteur et les angles de visée au centre de l'image (zénith 0° = nadir ; azimut vers le satellite, dans le sens horaire depuis le nord).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="165"/>
        <source>A raster whose RPC GDAL reads (GeoTIFF RPC tag, .RPB or _RPC.TXT beside it, NITF RPC00B), or an image with a WHU-TLC .rpc of the same name beside it.</source>
        <translation>Un raster dont GDAL lit la RPC (balise RPC GeoTIFF, .RPB ou _RPC.TXT à côté, NITF RPC00B), ou une image avec un .rpc WHU-TLC du même nom à côté.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="25"/>
        <source>Read the RPC from this file instead: .RPB, _RPC.TXT, WHU-TLC .rpc, Pléiades / SPOT DIMAP RPC .XML.</source>
        <translation>Lire plutôt la RPC dans ce fichier : .RPB, _RPC.TXT, .rpc WHU-TLC, .XML RPC DIMAP Pléiades / SPOT.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="166"/>
        <source>Metres above the WGS84 ellipsoid; empty: the RPC&apos;s HEIGHT_OFF.</source>
        <translation>Mètres au-dessus de l'ellipsoïde WGS84 ; vide : le HEIGHT_OFF de la RPC.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="167"/>
        <source>One polygon in EPSG:4326 with the fields file, height, zenith and azimuth (degrees).</source>
        <translation>Un polygone en EPSG:4326 avec les champs file, height, zenith et azimuth (degrés).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="176"/>
        <source>Projects points through an image&apos;s RPC camera model. &lt;b&gt;Ground to image&lt;/b&gt;: points in any CRS, at a height from a field or a constant (metres above the WGS84 ellipsoid; default the RPC&apos;s HEIGHT_OFF), get the pixel coordinates col (to the right), row (down) and in_image. &lt;b&gt;Image to ground&lt;/b&gt;: pixel coordinates from two fields, or the point geometry&apos;s x and y, at that height become points in EPSG:4326 with lon, lat and height. Pixels follow the RPC convention, (0, 0) the centre of the top-left pixel, unless GDAL&apos;s corner convention (+0.5 px) is chosen. A field name the input already has gets a suffix (col_2).</source>
        <translation>Projette des points par le modèle de caméra RPC d'une image. &lt;b&gt;Sol vers image&lt;/b&gt; : des points dans tout SCR, à une hauteur tirée d'un champ ou d'une constante (mètres au-dessus de l'ellipsoïde WGS84 ; par défaut le HEIGHT_OFF de la RPC), reçoivent les coordonnées pixel col (vers la droite), row (vers le bas) et in_image. &lt;b&gt;Image vers sol&lt;/b&gt; : des coordonnées pixel tirées de deux champs, ou les x et y de la géométrie, à cette hauteur deviennent des points en EPSG:4326 avec lon, lat et height. Les pixels suivent la convention RPC, (0, 0) au centre du pixel en haut à gauche, sauf si la convention des coins de GDAL (+0,5 px) est choisie. Un nom de champ que l'entrée possède déjà reçoit un suffixe (col_2).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="177"/>
        <source>Ground points in any CRS, or image points: x = column, y = row, or the two fields below.</source>
        <translation>Des points au sol dans tout SCR, ou des points image : x = colonne, y = ligne, ou les deux champs ci-dessous.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="178"/>
        <source>Ground to image adds col, row and in_image; image to ground makes points with lon, lat and height.</source>
        <translation>Sol vers image ajoute col, row et in_image ; image vers sol crée des points avec lon, lat et height.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="179"/>
        <source>Each point&apos;s height in metres above the WGS84 ellipsoid; empty: the constant height.</source>
        <translation>La hauteur de chaque point en mètres au-dessus de l'ellipsoïde WGS84 ; vide : la hauteur constante.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="180"/>
        <source>Metres above the WGS84 ellipsoid, for every point when no height field is given; empty: the RPC&apos;s HEIGHT_OFF.</source>
        <translation>Mètres au-dessus de l'ellipsoïde WGS84, pour chaque point quand aucun champ de hauteur n'est donné ; vide : le HEIGHT_OFF de la RPC.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="181"/>
        <source>Image to ground: the field with each point&apos;s column in pixels; empty: the geometry&apos;s x.</source>
        <translation>Image vers sol : le champ de la colonne de chaque point en pixels ; vide : le x de la géométrie.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="182"/>
        <source>Image to ground: the field with each point&apos;s row in pixels; empty: the geometry&apos;s y.</source>
        <translation>Image vers sol : le champ de la ligne de chaque point en pixels ; vide : le y de la géométrie.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="26"/>
        <source>Centre: (0, 0) is the centre of the top-left pixel, the RPC standard&apos;s convention. Corner: GDAL&apos;s, the centre convention + 0.5 px on both axes.</source>
        <translation>Centre : (0, 0) est le centre du pixel en haut à gauche, la convention de la norme RPC. Coin : celle de GDAL, la convention du centre + 0,5 px sur les deux axes.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="183"/>
        <source>Ground to image: the input points in their CRS with the new fields; image to ground: new points in EPSG:4326.</source>
        <translation>Sol vers image : les points d'entrée dans leur SCR avec les nouveaux champs ; image vers sol : de nouveaux points en EPSG:4326.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="202"/>
        <source>The same seed and parameters give byte-identical files.</source>
        <translation>La même graine et les mêmes paramètres donnent des fichiers identiques à l'octet près.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="203"/>
        <source>Width of every view in pixels.</source>
        <translation>Largeur de chaque vue en pixels.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="204"/>
        <source>Height of every view in pixels.</source>
        <translation>Hauteur de chaque vue en pixels.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="205"/>
        <source>Hills, mountains, urban blocks, or a mix of fields, villages, a town and woods.</source>
        <translation>Collines, montagnes, îlots urbains, ou un mélange de champs, de villages, d'une ville et de bois.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="206"/>
        <source>Forward, nadir and backward along track (two views: forward and backward), then cross-track views.</source>
        <translation>Avant, nadir et arrière le long de la trace (deux vues : avant et arrière), puis des vues latérales.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="207"/>
        <source>Metres per pixel of the nadir view: 2.1 as ZY-3, 0.5 as Pléiades.</source>
        <translation>Mètres par pixel de la vue nadir : 2,1 comme ZY-3, 0,5 comme Pléiades.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="210"/>
        <source>A new or empty folder for the scene&apos;s files.</source>
        <translation>Un dossier nouveau ou vide pour les fichiers de la scène.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="227"/>
        <source>Trains the TC-SatMVS network on a folder in the WHU-TLC layout (train/ and, for validation, test/) with the paper&apos;s recipe: RMSprop, learning rate 1e-3 halved after epochs 6, 8 and 12, batch 1. Every epoch is validated and logged (log.csv, log.json, curves.png); best.pt and last.pt are weights for the network parameter of the DSM algorithms, and checkpoint.pt lets a canceled run resume. Real views of your own, with their height range, can be added self-supervised (no reference DSM needed) to adapt the network to real imagery. Needs PyTorch; uses a CUDA GPU when there is one.</source>
        <translation>Entraîne le réseau TC-SatMVS sur un dossier au format WHU-TLC (train/ et, pour la validation, test/) selon la recette de l'article : RMSprop, taux d'apprentissage 1e-3 divisé par deux après les époques 6, 8 et 12, lots de 1. Chaque époque est validée et consignée (log.csv, log.json, curves.png) ; best.pt et last.pt sont des poids pour le paramètre réseau des algorithmes de MNS, et checkpoint.pt permet de reprendre un entraînement annulé. Des vues réelles à vous, avec leur plage de hauteurs, peuvent être ajoutées en auto-supervision (sans MNS de référence) pour adapter le réseau aux images réelles. Nécessite PyTorch ; utilise un GPU CUDA s'il y en a un.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="228"/>
        <source>A folder with train/ (and test/) in the WHU-TLC layout: image/, rpc/ and height/ per view; &apos;Synthetic multi-view scene&apos; and scripts/make_training_set.py make one.</source>
        <translation>Un dossier avec train/ (et test/) au format WHU-TLC : image/, rpc/ et height/ par vue ; « Scène multivue synthétique » et scripts/make_training_set.py en créent un.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="229"/>
        <source>Passes over the training split (25 in the paper).</source>
        <translation>Passes sur la partie d'entraînement (25 dans l'article).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="230"/>
        <source>RMSprop&apos;s starting rate, halved after epochs 6, 8 and 12.</source>
        <translation>Le taux initial de RMSprop, divisé par deux après les époques 6, 8 et 12.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="231"/>
        <source>Samples per epoch; 0: the whole training split.</source>
        <translation>Échantillons par époque ; 0 : toute la partie d'entraînement.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="232"/>
        <source>Rows of a random reference window cut from each sample; 0: the whole sample (128 x 256 windows make training on a CPU practical).</source>
        <translation>Lignes d'une fenêtre de référence aléatoire découpée dans chaque échantillon ; 0 : l'échantillon entier (des fenêtres de 128 x 256 rendent l'entraînement sur CPU praticable).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="233"/>
        <source>Columns of that window; 0: the whole sample.</source>
        <translation>Colonnes de cette fenêtre ; 0 : l'échantillon entier.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="234"/>
        <source>Test samples validated each epoch, spread through the split; 0: all.</source>
        <translation>Échantillons de test validés à chaque époque, répartis dans la partie ; 0 : tous.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="235"/>
        <source>Seeds every random draw: the same seed and data train the same way.</source>
        <translation>Initialise chaque tirage aléatoire : la même graine et les mêmes données entraînent de la même façon.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="236"/>
        <source>auto: a CUDA GPU when PyTorch sees one, else the CPU.</source>
        <translation>auto : un GPU CUDA quand PyTorch en voit un, sinon le CPU.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="237"/>
        <source>Fine-tune these weights (.pt, the shipped ones or your own) instead of starting from random ones.</source>
        <translation>Affiner ces poids (.pt, ceux livrés ou les vôtres) au lieu de partir de poids aléatoires.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="238"/>
        <source>Two or more images of one scene of your own, with RPCs and no reference DSM: every iteration adds a window of them, judged by how well the sources warped at the predicted heights match the reference.</source>
        <translation>Deux images ou plus d'une scène à vous, avec RPC et sans MNS de référence : chaque itération en ajoute une fenêtre, jugée sur la ressemblance entre les sources déformées aux hauteurs prédites et la référence.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="239"/>
        <source>The lowest surface height of the real scene, metres above the ellipsoid (required with real views).</source>
        <translation>La hauteur de surface la plus basse de la scène réelle, en mètres au-dessus de l'ellipsoïde (requise avec des vues réelles).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="240"/>
        <source>The highest surface height of the real scene, metres above the ellipsoid (required with real views).</source>
        <translation>La hauteur de surface la plus haute de la scène réelle, en mètres au-dessus de l'ellipsoïde (requise avec des vues réelles).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="241"/>
        <source>The weight of the real views&apos; photometric loss beside the labelled loss.</source>
        <translation>Le poids de la perte photométrique des vues réelles à côté de la perte étiquetée.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="242"/>
        <source>Continue from checkpoint.pt in the output folder when there is one.</source>
        <translation>Reprendre à partir du checkpoint.pt du dossier de sortie quand il y en a un.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="243"/>
        <source>Logs, checkpoints and weights (best.pt, last.pt).</source>
        <translation>Journaux, points de reprise et poids (best.pt, last.pt).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="286"/>
        <source>Two or more images of the same ground, each with an RPC (on the command line, repeat INPUTS=).</source>
        <translation>Deux images ou plus du même terrain, chacune avec une RPC (en ligne de commande, répéter INPUTS=).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="293"/>
        <source>The view whose geometry leads; default the most nadir one. Every view serves as reference in turn for the height maps.</source>
        <translation>La vue dont la géométrie sert de guide ; par défaut la plus proche du nadir. Chaque vue sert tour à tour de référence pour les cartes de hauteurs.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="294"/>
        <source>A .pt file from &apos;Train TC-SatMVS network&apos; or an adapted model; default the shipped weights.</source>
        <translation>Un fichier .pt issu d'« Entraîner le réseau TC-SatMVS » ou un modèle adapté ; par défaut les poids livrés.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="299"/>
        <source>Fine-tune TC-SatMVS on random windows of these views before matching, self-supervised (no reference heights): 100 iterations take about 3 minutes on a 2-core CPU. 0: no adaptation.</source>
        <translation>Affiner TC-SatMVS sur des fenêtres aléatoires de ces vues avant l'appariement, en auto-supervision (sans hauteurs de référence) : 100 itérations prennent environ 3 minutes sur un CPU à 2 cœurs. 0 : pas d'adaptation.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="300"/>
        <source>Save the adapted weights, to give as network weights for more of the same scene.</source>
        <translation>Enregistrer les poids adaptés, à donner comme poids du réseau pour d'autres parties de la même scène.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="345"/>
        <source>The DSM&apos;s cell in metres; default {} times the reference view&apos;s ground sampling distance.</source>
        <translation>La cellule du MNS en mètres ; par défaut {} fois la résolution au sol de la vue de référence.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="273"/>
        <source>Shift (2 parameters a view)</source>
        <translation>Translation (2 paramètres par vue)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="3"/>
        <source>Adjust RPCs (tie points, bias compensation)</source>
        <translation>Ajuster les RPC (points de liaison, compensation des biais)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="6"/>
        <source>The view held fixed when there are no control points; default the most nadir one.</source>
        <translation>La vue tenue fixe en l'absence de points d'appui ; par défaut la plus proche du nadir.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="9"/>
        <source>A new or empty folder for one VRT per view and adjustment.json.</source>
        <translation>Un dossier nouveau ou vide pour un VRT par vue et adjustment.json.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="10"/>
        <source>Canceled: nothing was written</source>
        <translation>Annulé : rien n'a été écrit</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="14"/>
        <source>Adjusted views</source>
        <translation>Vues ajustées</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="15"/>
        <source>Adjustment report (JSON)</source>
        <translation>Rapport d'ajustement (JSON)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="16"/>
        <source>Ground control point {}</source>
        <translation>Point d'appui {}</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="17"/>
        <source>{} ground control points</source>
        <translation>{} points d'appui</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="18"/>
        <source>Ground control points: the layer has no field {}</source>
        <translation>Points d'appui : la couche n'a pas de champ {}</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="19"/>
        <source>{}: tie residual RMS {:.3f} px → {:.3f} px ({} observations)</source>
        <translation>{} : RMS des résidus de liaison {:.3f} px → {:.3f} px ({} observations)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="20"/>
        <source>{}: no geometry</source>
        <translation>{} : pas de géométrie</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="21"/>
        <source>{}: height, col and row must be numbers</source>
        <translation>{} : height, col et row doivent être des nombres</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="324"/>
        <source>Orient the views first</source>
        <translation>Orienter d'abord les vues</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="358"/>
        <source>gaussian</source>
        <translation>gaussienne</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="104"/>
        <source>How the points make a cell&apos;s height: gaussian (default: the points within a cell of its centre, weighted by distance, so the surface at the centre, unbiased on slopes), the maximum in the cell (as the paper; it lies above the surface on slopes), the median or the mean.</source>
        <translation>Comment les points font la hauteur d'une cellule : gaussienne (par défaut : les points à moins d'une cellule de son centre, pondérés selon la distance, donc la surface au centre, sans biais sur les pentes), le maximum dans la cellule (comme l'article ; il se place au-dessus de la surface sur les pentes), la médiane ou la moyenne.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="113"/>
        <source>Pixels of lower confidence are dropped; default the matcher&apos;s threshold from heightmaps.json, else GCCC&apos;s {}.</source>
        <translation>Les pixels de confiance plus faible sont écartés ; par défaut le seuil de l'apparieur lu dans heightmaps.json, sinon celui de GCCC, {}.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="275"/>
        <source>The reference view, held fixed</source>
        <translation>La vue de référence, tenue fixe</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="276"/>
        <source>The views&apos; mean pointing (corrections smallest in total)</source>
        <translation>Le pointage moyen des vues (corrections les plus petites au total)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="277"/>
        <source>Tie points fix the views relative to each other, not to the ground. Reference: the reference view keeps its delivered RPC and the block sits where it points. Mean: every view is corrected, the corrections as small as possible in total, so the block sits where the views' average pointing puts it: with independent pointing errors of like size, 1/√n as far off on average.</source>
        <translation>Les points de liaison fixent les vues les unes par rapport aux autres, pas par rapport au sol. Référence : la vue de référence garde sa RPC livrée et le bloc se place là où elle pointe. Moyenne : chaque vue est corrigée, les corrections aussi petites que possible au total, et le bloc se place là où le pointage moyen des vues le met : avec des erreurs de pointage indépendantes de même ampleur, 1/√n fois moins loin en moyenne.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="197"/>
        <source>Ideal (exact RPCs, one sun, Lambertian, Gaussian blur)</source>
        <translation>Idéale (RPC exactes, un seul soleil, lambertienne, flou gaussien)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="198"/>
        <source>Real (pointing errors, reflectance, detector, jitter, JPEG 2000)</source>
        <translation>Réelle (erreurs de pointage, réflectance, détecteur, vibrations, JPEG 2000)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="201"/>
        <source>Generates a multi-view satellite scene with exact ground truth, to try the plugin without imagery and to train the network: terrain, water, roads, buildings and trees on a UTM grid, seen by pushbroom views from a 500 km orbit (forward +22°, nadir, backward −22° as ZY-3, then cross-track views), ray-cast with true occlusion, sun shading, shadows, blur and noise. &lt;b&gt;Realism&lt;/b&gt; Real adds what makes real views hard: RPCs that point off their camera, view-dependent reflectance, a detector's MTF, stripes, jitter, saturation, JPEG 2000. &lt;b&gt;Output folder&lt;/b&gt; (new or empty): view_i.tif, the height each pixel sees (height_i.tif), masks, visibility, dsm.tif, classes.tif, coverage.tif, scene.json and preview.png. The same seed gives byte-identical files.</source>
        <translation>Génère une scène satellite multivue avec une vérité terrain exacte, pour essayer l'extension sans images et pour entraîner le réseau : relief, eau, routes, bâtiments et arbres sur une grille UTM, vus par des vues pushbroom depuis une orbite de 500 km (avant +22°, nadir, arrière −22° comme ZY-3, puis des vues latérales), rendus par lancer de rayons avec occultation vraie, éclairage solaire, ombres, flou et bruit. &lt;b&gt;Réalisme&lt;/b&gt; Réelle ajoute ce qui rend les vues réelles difficiles : des RPC qui pointent à côté de leur caméra, une réflectance qui dépend de la vue, la FTM d'un détecteur, des rayures, des vibrations, la saturation, le JPEG 2000. &lt;b&gt;Dossier de sortie&lt;/b&gt; (nouveau ou vide) : view_i.tif, la hauteur que voit chaque pixel (height_i.tif), masques, visibilité, dsm.tif, classes.tif, coverage.tif, scene.json et preview.png. La même graine donne des fichiers identiques à l'octet près.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="208"/>
        <source>Ideal: every RPC is its camera&apos;s, one instant, a Lambertian world, a Gaussian PSF, 16-bit. Real: each RPC off its true camera by about a pixel (scene.json keeps the truth), Minnaert and specular reflectance, the detector&apos;s footprint and optics before sampling (aliasing), MTF restoration, column stripes, attitude jitter, 12-bit saturation, JPEG 2000 at 2.5 bits a pixel.</source>
        <translation>Idéale : chaque RPC est celle de sa caméra, un seul instant, un monde lambertien, une FEP gaussienne, 16 bits. Réelle : chaque RPC décalée d'environ un pixel de sa vraie caméra (scene.json garde la vérité), réflectance de Minnaert et spéculaire, empreinte du détecteur et optique avant l'échantillonnage (repliement), restauration de la FTM, rayures par colonne, vibrations d'attitude, saturation sur 12 bits, JPEG 2000 à 2,5 bits par pixel.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="209"/>
        <source>With Real: every view on another date, weeks to months apart: the sun moves (shadows too), vegetation, fields and water change brightness. Off: a same-pass set, seconds apart.</source>
        <translation>Avec Réelle : chaque vue à une autre date, à des semaines ou des mois d'écart : le soleil se déplace (les ombres aussi), la végétation, les champs et l'eau changent de luminosité. Désactivé : des vues d'un même passage, à quelques secondes d'écart.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="218"/>
        <source>Realism</source>
        <translation>Réalisme</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="219"/>
        <source>Views from different dates</source>
        <translation>Vues de dates différentes</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="221"/>
        <source>Views from different dates need the Real realism</source>
        <translation>Des vues de dates différentes demandent le réalisme Réelle</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="224"/>
        <source>{}: its RPC points ({:+.2f}, {:+.2f}) px off its camera</source>
        <translation>{} : sa RPC pointe à ({:+.2f}, {:+.2f}) px de sa caméra</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="67"/>
        <source>Canceled: no report was written</source>
        <translation>Annulé : aucun rapport n'a été écrit</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="100"/>
        <source>The second half of 'Reconstruct DSM from views': height maps in image geometry, each with its view's RPC (as 'Estimate height maps' writes them, edited or not), are checked for consistency between views, turned into points and rasterized into a DSM (by default each cell a Gaussian-weighted mean of the points near its centre). Pixels below the minimum confidence are dropped; with TC-SatMVS's σ rasters, a pixel no other map agrees with is kept where the network is certain of it and no other map contradicts it. For unedited maps the DSM equals that of 'Reconstruct DSM from views'.</source>
        <translation>La seconde moitié de « Reconstruire un MNS à partir des vues » : des cartes de hauteurs en géométrie image, chacune avec la RPC de sa vue (telles qu'« Estimer les cartes de hauteurs » les écrit, modifiées ou non), sont vérifiées pour leur cohérence entre vues, converties en points et rastérisées en un MNS (par défaut chaque cellule la moyenne pondérée par une gaussienne des points proches de son centre). Les pixels sous la confiance minimale sont écartés ; avec les rasters σ de TC-SatMVS, un pixel qu'aucune autre carte ne confirme est conservé là où le réseau en est sûr et où aucune autre carte ne le contredit. Pour des cartes non modifiées, le MNS est celui de « Reconstruire un MNS à partir des vues ».</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="352"/>
        <source>{}: file not found: {}</source>
        <translation>{} : fichier introuvable : {}</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="353"/>
        <source>RESOLUTION must be a positive number of metres, got {}</source>
        <translation>RESOLUTION doit être un nombre positif de mètres, reçu {}</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="354"/>
        <source>HEIGHT_MIN ({} m) must be below HEIGHT_MAX ({} m)</source>
        <translation>HEIGHT_MIN ({} m) doit être inférieur à HEIGHT_MAX ({} m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="282"/>
        <source>Where the tiles are matched. Empty: here, one after the other. local: a dask cluster of worker processes on this machine, one a core (local:4 for four). An address such as tcp://host:8786: a running dask scheduler (its workers need this plugin, see the README, &apos;Scale-out&apos;). The result is the same.</source>
        <translation>Où les tuiles sont appariées. Vide : ici, l'une après l'autre. local : une grappe dask de processus de travail sur cette machine, un par cœur (local:4 pour quatre). Une adresse telle que tcp://hôte:8786 : un ordonnanceur dask en service (ses processus de travail ont besoin de cette extension, voir le README, « Scale-out »). Le résultat est le même.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="283"/>
        <source>Where finished tiles are kept, on storage every worker sees. A run stopped midway (canceled, killed, a crash) and started again with the same folder, or the same output without one, reuses them. Default: a hidden folder beside the output, removed once the run succeeds.</source>
        <translation>Où les tuiles terminées sont conservées, sur un stockage que voit chaque processus de travail. Une exécution arrêtée en cours de route (annulée, tuée, un plantage) puis relancée avec le même dossier, ou la même sortie sans dossier, les réutilise. Par défaut : un dossier caché à côté de la sortie, supprimé une fois l'exécution réussie.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="330"/>
        <source>Dask scheduler (empty = in this process)</source>
        <translation>Ordonnanceur dask (vide = dans ce processus)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="331"/>
        <source>Work folder (finished tiles, for resumed runs)</source>
        <translation>Dossier de travail (tuiles terminées, pour reprendre une exécution)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="344"/>
        <source>Bounds the matching tiles ({} x {} pixels, halved until their matching fits in half of this) and the blocks the fusion reads the height maps in.</source>
        <translation>Borne les tuiles de l'appariement ({} x {} pixels, divisées par deux jusqu'à ce que leur appariement tienne dans la moitié de cette valeur) et les blocs par lesquels la fusion lit les cartes de hauteurs.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="114"/>
        <source>Monoplot image points</source>
        <translation>Monorestitution de points image</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="115"/>
        <source>Orthoimages and measuring</source>
        <translation>Orthoimages et mesure</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="116"/>
        <source>Measures in a single image: each image point (pixel coordinates of a view, from the point geometry&apos;s x = column and y = row, or from two fields) becomes the ground point where its line of sight through the RPC meets the DSM first, seen from the satellite, not a point at a constant height: a point on a roof lands on the roof. Output: 3-D points in the DSM&apos;s CRS with the input&apos;s fields, height (m above the ellipsoid), col, row and status: hit, outside the DSM, no intersection (the line of sight crosses only DSM holes) or outside the image.</source>
        <translation>Mesure dans une seule image : chaque point image (coordonnées pixel d'une vue, x = colonne et y = ligne de la géométrie du point, ou deux champs) devient le point du sol où sa ligne de visée par le RPC rencontre d'abord le MNS, vue du satellite, et non un point à hauteur constante : un point sur un toit tombe sur le toit. Sortie : points 3D dans le SCR du MNS avec les champs de l'entrée, height (m au-dessus de l'ellipsoïde), col, row et status : hit (touché), outside the DSM (hors du MNS), no intersection (la ligne de visée ne traverse que des trous du MNS) ou outside the image (hors de l'image).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="117"/>
        <source>Points in pixel coordinates of the image: x = column, y = row (or the two fields below).</source>
        <translation>Points en coordonnées pixel de l'image : x = colonne, y = ligne (ou les deux champs ci-dessous).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="118"/>
        <source>The view the points were measured in: a raster whose RPC GDAL reads.</source>
        <translation>La vue où les points ont été mesurés : un raster dont GDAL lit le RPC.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="119"/>
        <source>Heights above the WGS84 ellipsoid (metres), e.g. the output of Reconstruct DSM.</source>
        <translation>Hauteurs au-dessus de l'ellipsoïde WGS84 (mètres), par exemple la sortie de Reconstruire un MNS.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="120"/>
        <source>The field with each point&apos;s column in pixels; empty: the geometry&apos;s x.</source>
        <translation>Le champ de la colonne de chaque point, en pixels ; vide : le x de la géométrie.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="121"/>
        <source>The field with each point&apos;s row in pixels; empty: the geometry&apos;s y.</source>
        <translation>Le champ de la ligne de chaque point, en pixels ; vide : le y de la géométrie.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="122"/>
        <source>3-D points (x, y, height) in the DSM&apos;s CRS with the input&apos;s fields, height, col, row and status.</source>
        <translation>Points 3D (x, y, hauteur) dans le SCR du MNS avec les champs de l'entrée, height, col, row et status.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="123"/>
        <source>Canceled: no points were written</source>
        <translation>Annulé : aucun point n'a été écrit</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="124"/>
        <source>Image points</source>
        <translation>Points image</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="126"/>
        <source>Column field (default geometry x)</source>
        <translation>Champ de la colonne (par défaut le x de la géométrie)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="127"/>
        <source>Row field (default geometry y)</source>
        <translation>Champ de la ligne (par défaut le y de la géométrie)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="128"/>
        <source>Ground points</source>
        <translation>Points au sol</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="129"/>
        <source>No raster layer given for DSM</source>
        <translation>Aucune couche raster donnée pour DSM</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="131"/>
        <source>Cubic (spline)</source>
        <translation>Cubique (spline)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="132"/>
        <source>Nearest neighbour</source>
        <translation>Plus proche voisin</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="133"/>
        <source>Orthorectify image</source>
        <translation>Orthorectifier une image</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="134"/>
        <source>Puts an image with an RPC camera model on the map: every cell of the output grid takes the DSM&apos;s height there, goes through the RPC into the image and is resampled (bilinear, cubic or nearest). All bands, their data type and nodata are kept. &lt;b&gt;True orthoimage&lt;/b&gt; (default): cells the surface hides from the view, found along each cell&apos;s line of sight, are nodata, where a plain RPC warp shows the ghost of the building or tree that hides them. Without a DSM a constant height is used (default the RPC&apos;s HEIGHT_OFF). Defaults: the view&apos;s GSD, the DSM&apos;s CRS or the scene&apos;s UTM zone. Tiled, memory-bounded.</source>
        <translation>Place sur la carte une image munie d'un modèle RPC : chaque cellule de la grille de sortie prend la hauteur du MNS en ce lieu, passe par le RPC dans l'image et y est rééchantillonnée (bilinéaire, cubique ou plus proche voisin). Toutes les bandes, leur type et leur nodata sont conservés. &lt;b&gt;Vraie orthoimage&lt;/b&gt; (par défaut) : les cellules que la surface cache à la vue, trouvées le long de la ligne de visée de chaque cellule, sont nodata, là où un simple ré-échantillonnage RPC montre le fantôme du bâtiment ou de l'arbre qui les cache. Sans MNS, une hauteur constante est utilisée (par défaut HEIGHT_OFF du RPC). Par défaut : le GSD de la vue, le SCR du MNS ou la zone UTM de la scène. Par tuiles, mémoire bornée.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="135"/>
        <source>A raster whose RPC GDAL reads (GeoTIFF RPC tag, .RPB or _RPC.TXT beside it, NITF RPC00B); every band is orthorectified.</source>
        <translation>Un raster dont GDAL lit le RPC (balise RPC GeoTIFF, .RPB ou _RPC.TXT à côté, NITF RPC00B) ; chaque bande est orthorectifiée.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="139"/>
        <source>Output cell size in metres; empty: the view&apos;s ground sampling distance at the scene&apos;s height, to the centimetre.</source>
        <translation>Taille de cellule de sortie en mètres ; vide : la distance d'échantillonnage au sol de la vue à la hauteur de la scène, au centimètre.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="140"/>
        <source>A projected CRS (metres); empty: the DSM&apos;s CRS if projected, else the UTM zone of the image centre.</source>
        <translation>Un SCR projeté (mètres) ; vide : le SCR du MNS s'il est projeté, sinon la zone UTM du centre de l'image.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="141"/>
        <source>Bilinear (default), cubic spline, or nearest neighbour (keeps the image&apos;s values, for classes).</source>
        <translation>Bilinéaire (par défaut), spline cubique, ou plus proche voisin (garde les valeurs de l'image, pour des classes).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="142"/>
        <source>With a DSM: cells the surface hides from the view (a visibility test along the line of sight) become nodata instead of a ghost image. Off: a plain RPC warp.</source>
        <translation>Avec un MNS : les cellules que la surface cache à la vue (un test de visibilité le long de la ligne de visée) deviennent nodata au lieu d'une image fantôme. Désactivé : un simple ré-échantillonnage RPC.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="143"/>
        <source>The output is computed tile by tile within this memory.</source>
        <translation>La sortie est calculée tuile par tuile dans cette mémoire.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="144"/>
        <source>A tiled GeoTIFF with overviews, every band of the input, its data type and nodata (0 for integer images without one).</source>
        <translation>Un GeoTIFF en tuiles avec aperçus, chaque bande de l'entrée, son type et son nodata (0 pour les images entières qui n'en ont pas).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="145"/>
        <source>Canceled: no orthoimage was written</source>
        <translation>Annulé : aucune orthoimage n'a été écrite</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="147"/>
        <source>Constant height without a DSM (m); default HEIGHT_OFF</source>
        <translation>Hauteur constante sans MNS (m) ; par défaut HEIGHT_OFF</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="148"/>
        <source>Cell size (m); default the view&apos;s GSD</source>
        <translation>Taille de cellule (m) ; par défaut le GSD de la vue</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="149"/>
        <source>Output CRS; default the DSM&apos;s, else UTM</source>
        <translation>SCR de sortie ; par défaut celui du MNS, sinon UTM</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="150"/>
        <source>Resampling</source>
        <translation>Rééchantillonnage</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="151"/>
        <source>True orthoimage: hidden cells nodata</source>
        <translation>Vraie orthoimage : cellules cachées en nodata</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="152"/>
        <source>Memory for a tile (GB)</source>
        <translation>Mémoire pour une tuile (Go)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="153"/>
        <source>Orthoimage</source>
        <translation>Orthoimage</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="154"/>
        <source>{} x {} cells at {:.2f} m in {}: {:.1f}% with a value, {:.1f}% hidden</source>
        <translation>{} x {} cellules de {:.2f} m en {} : {:.1f} % avec une valeur, {:.1f} % cachées</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="308"/>
        <source>A folder for each view&apos;s height map on the DSM&apos;s grid (one _height_ortho.tif a view): its pixels placed at their own heights, so that each view&apos;s heights can be compared with the DSM on the map.</source>
        <translation>Un dossier pour la carte des hauteurs de chaque vue sur la grille du MNS (un _height_ortho.tif par vue) : ses pixels placés à leur propre hauteur, pour comparer sur la carte les hauteurs de chaque vue au MNS.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="341"/>
        <source>Height maps on the map folder</source>
        <translation>Dossier des cartes des hauteurs sur la carte</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="287"/>
        <source>Automatic: the matcher the shipped weights&apos; card takes for the reference view&apos;s ground sampling distance.</source>
        <translation>Automatique : l'apparieur que la fiche des poids livrés retient pour la résolution au sol de la vue de référence.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="269"/>
        <source>TC-SatMVS refining GCCC (the network searches around GCCC&apos;s heights; both averaged)</source>
        <translation>TC-SatMVS affinant GCCC (le réseau cherche autour des hauteurs de GCCC ; moyenne des deux)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="310"/>
        <source>Automatic, by the shipped weights&apos; card for the reference view&apos;s ground sampling distance: {}; else GCCC.</source>
        <translation>Automatique, selon la fiche des poids livrés pour la résolution au sol de la vue de référence : {} ; sinon GCCC.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="311"/>
        <source>no rule</source>
        <translation>aucune règle</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="347"/>
        <source>TC-SatMVS refining GCCC from {} m GSD</source>
        <translation>TC-SatMVS affinant GCCC à partir de {} m de résolution au sol</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="348"/>
        <source>TC-SatMVS from {} m</source>
        <translation>TC-SatMVS à partir de {} m</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="349"/>
        <source>TC-SatMVS adapted to the views from {} m when adaptation iterations are given</source>
        <translation>TC-SatMVS adapté aux vues à partir de {} m quand des itérations d'adaptation sont données</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="288"/>
        <source>The band of every view that tie points and heights are matched on, from 1; 0 matches the mean of a view&apos;s bands (a multispectral image). A view without that band is named before any work.</source>
        <translation>La bande de chaque vue sur laquelle les points de liaison et les hauteurs sont appariés, à partir de 1 ; 0 apparie la moyenne des bandes d'une vue (une image multispectrale). Une vue sans cette bande est signalée avant tout calcul.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="312"/>
        <source>Band to match (0 = the mean of all bands)</source>
        <translation>Bande à apparier (0 = la moyenne de toutes les bandes)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="289"/>
        <source>Rasters in each view&apos;s geometry, non-zero where the view must not be used (clouds, water, a product&apos;s black border): those pixels get no height. A view&apos;s nodata is never used either.</source>
        <translation>Rasters dans la géométrie de chaque vue, non nuls là où la vue ne doit pas servir (nuages, eau, bord noir d'un produit) : ces pixels n'ont pas de hauteur. Le nodata d'une vue ne sert jamais non plus.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="5"/>
        <source>The tie points are sought there; the corrections go into each whole view&apos;s RPC. </source>
        <translation>Les points de liaison y sont cherchés ; les corrections vont dans le RPC de chaque vue entière. </translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="91"/>
        <source>Each height map is its view&apos;s window, with the RPC cropped to it. </source>
        <translation>Chaque carte de hauteurs est la fenêtre de sa vue, avec le RPC recadré sur elle. </translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="146"/>
        <source>The orthoimage covers this extent, within the image&apos;s footprint (and the DSM). </source>
        <translation>L'orthoimage couvre cette emprise, dans l'empreinte de l'image (et le MNS). </translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="158"/>
        <source>The DSM covers the extent. </source>
        <translation>Le MNS couvre l'emprise. </translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="278"/>
        <source>From its vertical CRS (without one: EGM96 geoid)</source>
        <translation>D'après son SCR vertical (sans : géoïde EGM96)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="279"/>
        <source>Above the EGM96 geoid</source>
        <translation>Au-dessus du géoïde EGM96</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="280"/>
        <source>Above the EGM2008 geoid</source>
        <translation>Au-dessus du géoïde EGM2008</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="281"/>
        <source>Above the WGS84 ellipsoid</source>
        <translation>Au-dessus de l'ellipsoïde WGS84</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="290"/>
        <source>Any DEM of the area (Copernicus GLO-30, SRTM, a national DEM), in any CRS, as CARS&apos;s initial elevation: the run searches the DEM&apos;s heights over the area instead of the RPCs&apos; kilometre-wide range, and each tile the DEM&apos;s heights over its own footprint, widened by the margin. A DEM that does not cover the area is named before any work.</source>
        <translation>Tout MNT de la zone (Copernicus GLO-30, SRTM, un MNT national), dans tout SCR, comme l'élévation initiale de CARS : le calcul cherche les hauteurs du MNT sur la zone au lieu de la plage kilométrique des RPC, et chaque tuile les hauteurs du MNT sur sa propre empreinte, élargies de la marge. Un MNT qui ne couvre pas la zone est signalé avant tout calcul.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="291"/>
        <source>Which heights the DEM holds; they are converted to ellipsoidal heights through PROJ&apos;s geoid grids. GLO-30 and SRTM hold geoid heights (EGM2008, EGM96), which files rarely say.</source>
        <translation>Les hauteurs que contient le MNT ; elles sont converties en hauteurs ellipsoïdales par les grilles de géoïde de PROJ. GLO-30 et SRTM contiennent des altitudes (EGM2008, EGM96), ce que les fichiers disent rarement.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="292"/>
        <source>Metres searched below and above the DEM&apos;s heights over each footprint: the DEM&apos;s own error and what its cells average away (towers, tall trees, what was built since). Raise it for a city of towers.</source>
        <translation>Mètres cherchés sous et au-dessus des hauteurs du MNT sur chaque empreinte : l'erreur propre du MNT et ce que ses cellules moyennent (tours, grands arbres, ce qui a été construit depuis). L'augmenter pour une ville de tours.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="315"/>
        <source>Any CRS; on the command line xmin,xmax,ymin,ymax [EPSG:code] (without a CRS: degrees of longitude and latitude).</source>
        <translation>Tout SCR ; en ligne de commande xmin,xmax,ymin,ymax [EPSG:code] (sans SCR : degrés de longitude et latitude).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="316"/>
        <source>EXTENT: the area of interest is empty</source>
        <translation>EXTENT : la zone d'intérêt est vide</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="318"/>
        <source>The coarse DEM&apos;s heights</source>
        <translation>Hauteurs du MNT grossier</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="319"/>
        <source>Margin around the coarse DEM&apos;s heights (m)</source>
        <translation>Marge autour des hauteurs du MNT grossier (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="343"/>
        <source>EXTENT has no CRS: read as degrees of longitude and latitude (EPSG:4326)</source>
        <translation>EXTENT n'a pas de SCR : lu en degrés de longitude et latitude (EPSG:4326)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="351"/>
        <source>Only the part of each view that this extent reaches through its RPC over the height range is read and matched (as s2p&apos;s and CARS&apos;s roi), so a small area of a full scene costs about what the same area cut out beforehand costs. An extent that misses a view is named before any work. </source>
        <translation>Seule la partie de chaque vue que cette emprise atteint par son RPC sur la plage de hauteurs est lue et appariée (comme le roi de s2p et de CARS) : une petite zone d'une scène entière coûte à peu près ce que coûte la même zone découpée au préalable. Une emprise qui manque une vue est signalée avant tout calcul. </translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="342"/>
        <source> Refining: GCCC's height of each pixel is the centre of the network's fine search, and the output height {:g} × GCCC's + {:g} × the refined + {:g} × the plain network's.</source>
        <translation> Affinage : la hauteur de GCCC de chaque pixel est le centre de la recherche fine du réseau, et la hauteur produite vaut {:g} × celle de GCCC + {:g} × l'affinée + {:g} × celle du réseau seul.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="350"/>
        <source> The plain network&apos;s share from {:g} m GSD; below, the refined heights take it.</source>
        <translation> La part du réseau seul à partir de {:g} m de GSD ; en dessous, les hauteurs affinées la prennent.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="7"/>
        <source>Points whose geometry is the ground point (any CRS), with the fields height (m, in the vertical datum), image (the view&apos;s file name), col and row (pixels, RPC convention).</source>
        <translation>Points dont la géométrie est le point au sol (tout SCR), avec les champs height (m, dans le référentiel vertical), image (le nom de fichier de la vue), col et row (pixels, convention RPC).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="8"/>
        <source>The control points&apos; heights.</source>
        <translation>Les hauteurs des points d'appui.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="92"/>
        <source>Those of the minimum and maximum heights typed here; the height maps hold ellipsoidal heights, as their RPCs.</source>
        <translation>Celles des hauteurs minimale et maximale saisies ici ; les cartes de hauteurs contiennent des hauteurs ellipsoïdales, comme leurs RPC.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="136"/>
        <source>Heights in metres in a projected or geographic CRS, e.g. the output of Reconstruct DSM: above the WGS84 ellipsoid, or above the EGM96 or EGM2008 geoid where its CRS says so (converted). Empty: the constant height below.</source>
        <translation>Hauteurs en mètres dans un SCR projeté ou géographique, par exemple la sortie de Reconstruire un MNS : au-dessus de l'ellipsoïde WGS84, ou du géoïde EGM96 ou EGM2008 là où son SCR le dit (converties). Vide : la hauteur constante ci-dessous.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="137"/>
        <source>Metres in the vertical datum, used only without a DSM; empty: the RPC&apos;s HEIGHT_OFF.</source>
        <translation>Mètres dans le référentiel vertical, utilisée seulement sans MNS ; vide : le HEIGHT_OFF du RPC.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="138"/>
        <source>The constant height&apos;s (a geoid height is converted at the image&apos;s centre).</source>
        <translation>Celui de la hauteur constante (une altitude au-dessus du géoïde est convertie au centre de l'image).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="284"/>
        <source>WGS84 ellipsoidal heights (as the RPCs)</source>
        <translation>Hauteurs ellipsoïdales WGS84 (comme les RPC)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="285"/>
        <source>EGM2008 geoid heights (needs PROJ&apos;s us_nga_egm08_25 grid)</source>
        <translation>Altitudes au-dessus du géoïde EGM2008 (nécessite la grille us_nga_egm08_25 de PROJ)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="295"/>
        <source>The lowest surface height to search, metres in the vertical datum; default the coarse DEM's, else the tie points' (their 1st percentile less half their spread, at least 100 m), within the RPCs' (HEIGHT_OFF − HEIGHT_SCALE, the highest over the views). A tight range is faster and safer.</source>
        <translation>La plus basse hauteur de surface à chercher, en mètres dans le référentiel vertical ; par défaut celle du MNT grossier, sinon celle des points de liaison (leur 1er centile moins la moitié de leur étendue, au moins 100 m), dans la plage des RPC (HEIGHT_OFF − HEIGHT_SCALE, la plus haute sur les vues). Une plage étroite est plus rapide et plus sûre.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="296"/>
        <source>The highest surface height to search, metres in the vertical datum; default the coarse DEM&apos;s, else the tie points&apos; (their 99th percentile plus half their spread, at least 100 m), within the RPCs&apos; (HEIGHT_OFF + HEIGHT_SCALE, the lowest over the views).</source>
        <translation>La plus haute hauteur de surface à chercher, en mètres dans le référentiel vertical ; par défaut celle du MNT grossier, sinon celle des points de liaison (leur 99e centile plus la moitié de leur étendue, au moins 100 m), dans la plage des RPC (HEIGHT_OFF + HEIGHT_SCALE, la plus basse sur les vues).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="301"/>
        <source>The DSM&apos;s map CRS; default the UTM zone of the scene centre. Its heights: the vertical datum.</source>
        <translation>Le SCR cartographique du MNS ; par défaut la zone UTM du centre de la scène. Ses hauteurs : le référentiel vertical.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="302"/>
        <source>The DSM&apos;s and the point cloud&apos;s heights, and the minimum and maximum heights typed here; the outputs&apos; CRS says which (compound with EGM96 or EGM2008 heights, or 3-D with ellipsoidal heights).</source>
        <translation>Les hauteurs du MNS et du nuage de points, et les hauteurs minimale et maximale saisies ici ; le SCR des sorties dit lesquelles (composé avec des altitudes EGM96 ou EGM2008, ou 3D avec des hauteurs ellipsoïdales).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="303"/>
        <source>The DSM GeoTIFF (float32, metres, nodata −9999, overviews), its CRS saying which heights it holds.</source>
        <translation>Le GeoTIFF du MNS (float32, mètres, nodata −9999, aperçus), son SCR disant quelles hauteurs il contient.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="304"/>
        <source>The fused points, LAS 1.4 or compressed LAZ by the file's name: each with its view's colour and intensity, its view's index (point source id and the extra dimension 'view') and, with the network, its height σ (extra dimension 'sigma', m); the CRS with its heights in the header.</source>
        <translation>Les points fusionnés, en LAS 1.4 ou LAZ compressé selon le nom du fichier : chacun avec la couleur et l'intensité de sa vue, l'indice de sa vue (point source id et la dimension supplémentaire « view ») et, avec le réseau, le σ de sa hauteur (dimension supplémentaire « sigma », m) ; le SCR et ses hauteurs dans l'en-tête.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="305"/>
        <source>A folder for four rasters on the DSM&apos;s grid: the points in each cell (_points), the spread of their heights in metres (_spread), the views that contributed as a bit mask (_views: bit i = view i of the summary) and the cells FILL_HOLES filled (_filled = 1).</source>
        <translation>Un dossier pour quatre rasters sur la grille du MNS : les points de chaque cellule (_points), la dispersion de leurs hauteurs en mètres (_spread), les vues qui y ont contribué en masque de bits (_views : bit i = vue i du résumé) et les cellules comblées par FILL_HOLES (_filled = 1).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="306"/>
        <source>Everything the run did and made, field by field; default beside the DSM.</source>
        <translation>Tout ce que le calcul a fait et produit, champ par champ ; par défaut à côté du MNS.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="307"/>
        <source>A page that opens offline: the views&apos; footprints, angles and base-to-height ratios, the orientation, the matcher and why, coverage per view, the DSM and its quality layers, timings, memory and the qgis_process command that reproduces the run; its log beside it (.log).</source>
        <translation>Une page qui s'ouvre hors ligne : les empreintes, angles et rapports base/hauteur des vues, l'orientation, l'apparieur et pourquoi, la couverture par vue, le MNS et ses couches de qualité, les durées, la mémoire et la commande qgis_process qui refait le calcul ; son journal à côté (.log).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="334"/>
        <source>Point cloud (LAZ or LAS)</source>
        <translation>Nuage de points (LAZ ou LAS)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="335"/>
        <source>LAZ files (*.laz);;LAS files (*.las)</source>
        <translation>Fichiers LAZ (*.laz);;Fichiers LAS (*.las)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="336"/>
        <source>Quality layers folder</source>
        <translation>Dossier des couches de qualité</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="337"/>
        <source>Run summary (JSON)</source>
        <translation>Résumé du calcul (JSON)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="338"/>
        <source>Run report (HTML)</source>
        <translation>Rapport du calcul (HTML)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="339"/>
        <source>Vertical datum</source>
        <translation>Référentiel vertical</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="340"/>
        <source>Which heights: above the WGS84 ellipsoid (the RPCs&apos; own, the default) or above the EGM96 or EGM2008 geoid (as national DEMs, GLO-30 and SRTM; in France about 50 m below the ellipsoidal), converted through PROJ&apos;s geoid grids. </source>
        <translation>Quelles hauteurs : au-dessus de l'ellipsoïde WGS84 (celles des RPC, par défaut) ou du géoïde EGM96 ou EGM2008 (comme les MNT nationaux, GLO-30 et SRTM ; en France environ 50 m sous les ellipsoïdales), converties par les grilles de géoïde de PROJ. </translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="38"/>
        <source>As its CRS says (ellipsoidal without a vertical CRS)</source>
        <translation>Comme le dit son SCR (ellipsoïdales sans SCR vertical)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="54"/>
        <source>Ellipsoidal heights, or geoid heights (EGM96, EGM2008) converted with PROJ&apos;s geoid grid; by default what the raster&apos;s CRS says (a DSM of this plugin says which), ellipsoidal where it says nothing.</source>
        <translation>Hauteurs ellipsoïdales, ou altitudes au-dessus du géoïde (EGM96, EGM2008) converties avec la grille de géoïde de PROJ ; par défaut ce que dit le SCR du raster (un MNS de cette extension le dit), ellipsoïdales s'il ne dit rien.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="63"/>
        <source>The DSM and the reference are compared in strips of rows within this memory, whatever their size (a full scene's 16,000² cells included); the figures are those of the whole grids.</source>
        <translation>Le MNS et la référence sont comparés par bandes de lignes dans cette mémoire, quelle que soit leur taille (les 16 000² cellules d'une scène entière comprises) ; les indicateurs sont ceux des grilles entières.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="157"/>
        <source>Turns two or more satellite images with RPC camera models into a DSM. The views are first oriented to each other (tie points, RPC bias compensation); then every view serves as reference in turn and gets a height map, tile by tile, from a matcher: &lt;b&gt;TC-SatMVS&lt;/b&gt; (the network of Zhao et al. 2024), &lt;b&gt;GCCC&lt;/b&gt; (multi-image correlation after SAT-PP) or, by default, GCCC refined by the network. Heights consistent between views become points in the output CRS (default the scene&apos;s UTM zone), rasterized at {} times the GSD, in ellipsoidal or geoid heights. Every run writes an HTML report and a JSON summary. Optional: a LAZ/LAS point cloud, quality layers and each view&apos;s height maps. Needs PyTorch.</source>
        <translation>Transforme deux images satellite ou plus avec des modèles de caméra RPC en MNS. Les vues sont d'abord orientées entre elles (points de liaison, compensation du biais des RPC) ; puis chaque vue sert tour à tour de référence et reçoit une carte de hauteurs, tuile par tuile, d'un apparieur : &lt;b&gt;TC-SatMVS&lt;/b&gt; (le réseau de Zhao et al. 2024), &lt;b&gt;GCCC&lt;/b&gt; (corrélation multi-images d'après SAT-PP) ou, par défaut, GCCC affiné par le réseau. Les hauteurs cohérentes entre vues deviennent des points dans le SCR de sortie (par défaut la zone UTM de la scène), rastérisés à {} fois la GSD, en hauteurs ellipsoïdales ou au-dessus du géoïde. Chaque calcul écrit un rapport HTML et un résumé JSON. En option : un nuage de points LAZ/LAS, des couches de qualité et les cartes de hauteurs de chaque vue. Nécessite PyTorch.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="4"/>
        <source>Orients two or more views with RPCs to each other: tie points are matched between every pair of views by correlation guided by the RPCs, and a block adjustment corrects each view's RPC in image space — a shift or an affine (Grodecki &amp; Dial 2003) — with the reference view held fixed (or, with ANCHOR, every view corrected as little as possible in total). With ground control points the orientation is absolute and every view is corrected. &lt;b&gt;Output folder&lt;/b&gt;: one VRT per view over the untouched image, carrying the adjusted RPC (open it as the image), and adjustment.json with each view's parameters and its tie-point residuals before and after.</source>
        <translation>Oriente deux vues ou plus avec RPC les unes par rapport aux autres : des points de liaison sont appariés entre chaque paire de vues par corrélation guidée par les RPC, et une compensation en bloc corrige le RPC de chaque vue dans l'espace image — une translation ou une affinité (Grodecki &amp; Dial 2003) — la vue de référence restant fixe (ou, avec ANCHOR, chaque vue corrigée aussi peu que possible au total). Avec des points d'appui, l'orientation est absolue et chaque vue est corrigée. &lt;b&gt;Dossier de sortie&lt;/b&gt; : un VRT par vue sur l'image intacte, portant le RPC ajusté (ouvrez-le comme l'image), et adjustment.json avec les paramètres de chaque vue et ses résidus de points de liaison avant et après.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="11"/>
        <source>Reference view</source>
        <translation>Vue de référence</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="12"/>
        <source>Ground control points</source>
        <translation>Points d'appui</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="31"/>
        <source>{} is deprecated and goes in the next version: use {}</source>
        <translation>{} est obsolète et disparaît à la prochaine version : utilisez {}</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="70"/>
        <source>Class raster</source>
        <translation>Raster de classes</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="71"/>
        <source>Region raster (evaluate where value ≥ REGION_MIN)</source>
        <translation>Raster de région (évaluer là où la valeur ≥ REGION_MIN)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="107"/>
        <source>Confidences (same order)</source>
        <translation>Confiances (même ordre)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="108"/>
        <source>Height σ rasters (same order)</source>
        <translation>Rasters σ des hauteurs (même ordre)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="111"/>
        <source>Minimum confidence (default the matcher&apos;s)</source>
        <translation>Confiance minimale (par défaut celle de l'apparieur)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="253"/>
        <source>Start from weights (fine-tuning)</source>
        <translation>Partir de poids (affinage)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="254"/>
        <source>Real views of one scene, unlabelled (self-supervised)</source>
        <translation>Vues réelles d'une scène, sans étiquettes (auto-supervisé)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="274"/>
        <source>Affine (6 parameters a view: translation, scale and shear, M_RPC2)</source>
        <translation>Affine (6 paramètres par vue : translation, échelle et cisaillement, M_RPC2)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="297"/>
        <source>Tie points between the views and a block adjustment of their RPCs before matching, as s2p and CARS do: delivered RPCs point a few tenths of a pixel to pixels apart, which costs correlation and puts each view&apos;s heights at another level. Off: the RPCs as delivered.</source>
        <translation>Points de liaison entre les vues et compensation en bloc de leurs RPC avant l'appariement, comme le font s2p et CARS : les RPC livrés visent à quelques dixièmes de pixel à quelques pixels les uns des autres, ce qui coûte en corrélation et place les hauteurs de chaque vue à un autre niveau. Désactivé : les RPC tels que livrés.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="298"/>
        <source>Shift: a translation in image space per view (RPC bias compensation, as s2p and CARS); affine: translation, scale and shear per view, for drifts across a long image.</source>
        <translation>Translation : une translation dans l'espace image par vue (compensation du biais des RPC, comme s2p et CARS) ; affine : translation, échelle et cisaillement par vue, pour les dérives le long d'une image longue.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="313"/>
        <source>Masks, one per view in the views&apos; order</source>
        <translation>Masques, un par vue dans l'ordre des vues</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="314"/>
        <source>Area of interest</source>
        <translation>Zone d'intérêt</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="317"/>
        <source>Coarse DEM for the heights</source>
        <translation>MNT grossier pour les hauteurs</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="321"/>
        <source>Network weights (default the shipped ones)</source>
        <translation>Poids du réseau (par défaut ceux livrés)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="325"/>
        <source>Correction of each view&apos;s RPC</source>
        <translation>Correction du RPC de chaque vue</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="326"/>
        <source>What holds the oriented views</source>
        <translation>Ce qui maintient les vues orientées</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="333"/>
        <source>Output CRS</source>
        <translation>SCR de sortie</translation>
    </message>
</context>
</TS>
