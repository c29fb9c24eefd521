<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr_FR">
<context>
    <name>TCSatMVS</name>
    <message>
        <location filename="../build/i18n/strings.py" line="3"/>
        <source>RPC geometry</source>
        <translation>Géométrie RPC</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="4"/>
        <source>This algorithm needs PyTorch, which the Python of this QGIS ({}) cannot import. Install it with: {} (or run &apos;make setup&apos; in the plugin&apos;s checkout; see the README, &apos;Installing PyTorch&apos;).</source>
        <translation>Cet algorithme nécessite PyTorch, que le Python de ce QGIS ({}) ne peut pas importer. Installez-le avec : {} (ou lancez « make setup » dans le dépôt de l'extension ; voir le README, « Installing PyTorch »).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="5"/>
        <source>No raster layer given for {}</source>
        <translation>Aucune couche raster fournie pour {}</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="6"/>
        <source>Layer &apos;{}&apos;: {}</source>
        <translation>Couche « {} » : {}</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="7"/>
        <source>DSM grid (resample the reference)</source>
        <translation>Grille du MNS (rééchantillonner la référence)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="8"/>
        <source>Reference grid (resample the DSM)</source>
        <translation>Grille de la référence (rééchantillonner le MNS)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="9"/>
        <source>Ellipsoidal heights</source>
        <translation>Hauteurs ellipsoïdales</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="10"/>
        <source>EGM96 geoid heights</source>
        <translation>Altitudes au-dessus du géoïde EGM96</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="11"/>
        <source>EGM2008 geoid heights</source>
        <translation>Altitudes au-dessus du géoïde EGM2008</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="12"/>
        <source>Bilinear</source>
        <translation>Bilinéaire</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="13"/>
        <source>Average</source>
        <translation>Moyenne</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="14"/>
        <source>Maximum (matches a max-aggregated DSM)</source>
        <translation>Maximum (comme un MNS agrégé par le maximum)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="15"/>
        <source>Median</source>
        <translation>Médiane</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="24"/>
        <source>DSM accuracy report</source>
        <translation>Rapport de précision du MNS</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="25"/>
        <source>Accuracy</source>
        <translation>Précision</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="26"/>
        <source>Compares a DSM with a reference (LiDAR, a national DEM, another pipeline's DSM) on cells valid in both; differences are DSM minus reference, in metres.&lt;br&gt;&lt;br&gt;&lt;b&gt;Figures&lt;/b&gt;: MAE, RMSE, share within 2.5 m and 7.5 m, completeness (valid DSM cells over valid reference cells) after Zhao et al. 2024, Eq. 12-15; mean (bias), median, standard deviation, NMAD (1.4826 · median |d − median d|), LE90, max |d|, shares &amp;lt; 2 m, 2-5 m, &gt; 5 m; per class (optional class raster, integers &gt; 0) and per slope bin of the reference.&lt;br&gt;&lt;b&gt;Co-registration&lt;/b&gt; (default on): the horizontal and vertical shift by Nuth &amp; Kääb (2011), iterated to convergence, is reported in metres (the translation that moves the DSM onto the reference) and applied before the co-registered figures; raw figures are always reported too.&lt;br&gt;&lt;b&gt;Evaluation grid&lt;/b&gt;: the DSM's (the reference is resampled bilinearly, nodata-aware, or by average, maximum or median when it is much finer) or the reference's.&lt;br&gt;&lt;b&gt;Region&lt;/b&gt; (optional raster): only cells whose value is at least REGION_MIN are evaluated (an area of interest; a synthetic scene's coverage.tif with 3 = the tri-view overlap).&lt;br&gt;&lt;b&gt;Vertical datum&lt;/b&gt;: ellipsoidal unless flagged as EGM96 / EGM2008 (PROJ's geoid grids; a clear error when missing).&lt;br&gt;&lt;b&gt;Outputs&lt;/b&gt;: a self-contained HTML report (difference map, histogram, hillshades, error against slope, provenance), a JSON file with every figure (shares as fractions 0-1), an optional difference raster, and the main figures as algorithm outputs.</source>
        <translation>Compare un MNS à une référence (LiDAR, MNT national, MNS d'une autre chaîne) sur les cellules valides dans les deux ; les différences sont MNS moins référence, en mètres.&lt;br&gt;&lt;br&gt;&lt;b&gt;Indicateurs&lt;/b&gt; : MAE, RMSE, part à moins de 2,5 m et 7,5 m, complétude (cellules valides du MNS sur cellules valides de la référence) d'après Zhao et al. 2024, éq. 12-15 ; moyenne (biais), médiane, écart type, NMAD (1,4826 · médiane |d − médiane d|), LE90, max |d|, parts &amp;lt; 2 m, 2-5 m, &gt; 5 m ; par classe (raster de classes facultatif, entiers &gt; 0) et par classe de pente de la référence.&lt;br&gt;&lt;b&gt;Co-recalage&lt;/b&gt; (activé par défaut) : le décalage horizontal et vertical de Nuth &amp; Kääb (2011), itéré jusqu'à convergence, est donné en mètres (la translation qui amène le MNS sur la référence) et appliqué avant les indicateurs co-recalés ; les indicateurs bruts sont toujours donnés aussi.&lt;br&gt;&lt;b&gt;Grille d'évaluation&lt;/b&gt; : celle du MNS (la référence est rééchantillonnée en bilinéaire en tenant compte du nodata, ou par moyenne, maximum ou médiane si elle est bien plus fine) ou celle de la référence.&lt;br&gt;&lt;b&gt;Région&lt;/b&gt; (raster facultatif) : seules les cellules dont la valeur vaut au moins REGION_MIN sont évaluées (une zone d'intérêt ; le coverage.tif d'une scène synthétique avec 3 = le recouvrement des trois vues).&lt;br&gt;&lt;b&gt;Référence verticale&lt;/b&gt; : ellipsoïdale sauf indication EGM96 / EGM2008 (grilles de géoïde de PROJ ; erreur explicite si elles manquent).&lt;br&gt;&lt;b&gt;Sorties&lt;/b&gt; : un rapport HTML autonome (carte des différences, histogramme, ombrages, erreur selon la pente, provenance), un fichier JSON avec tous les indicateurs (parts en fractions 0-1), un raster de différences facultatif, et les principaux indicateurs comme sorties de l'algorithme.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="27"/>
        <source>DSM to evaluate</source>
        <translation>MNS à évaluer</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="28"/>
        <source>Reference DSM</source>
        <translation>MNS de référence</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="29"/>
        <source>Class raster (optional)</source>
        <translation>Raster de classes (facultatif)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="30"/>
        <source>Region raster (optional: evaluate where value ≥ REGION_MIN)</source>
        <translation>Raster de région (facultatif : évaluer là où la valeur ≥ REGION_MIN)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="31"/>
        <source>Region minimum value</source>
        <translation>Valeur minimale de la région</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="32"/>
        <source>Co-register (Nuth &amp; Kääb)</source>
        <translation>Co-recaler (Nuth &amp; Kääb)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="33"/>
        <source>Evaluation grid</source>
        <translation>Grille d'évaluation</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="34"/>
        <source>Reference resampling onto the DSM grid</source>
        <translation>Rééchantillonnage de la référence sur la grille du MNS</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="35"/>
        <source>DSM heights</source>
        <translation>Hauteurs du MNS</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="36"/>
        <source>Reference heights</source>
        <translation>Hauteurs de la référence</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="37"/>
        <source>HTML report</source>
        <translation>Rapport HTML</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="38"/>
        <source>HTML files (*.html)</source>
        <translation>Fichiers HTML (*.html)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="39"/>
        <source>JSON figures</source>
        <translation>Indicateurs JSON</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="40"/>
        <source>JSON files (*.json)</source>
        <translation>Fichiers JSON (*.json)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="41"/>
        <source>Difference raster (DSM − reference)</source>
        <translation>Raster des différences (MNS − référence)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="42"/>
        <source>Both a DSM and a reference raster are needed</source>
        <translation>Il faut un MNS et un raster de référence</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="43"/>
        <source>MAE {:.3f} m, RMSE {:.3f} m, completeness {:.1f}%</source>
        <translation>MAE {:.3f} m, RMSE {:.3f} m, complétude {:.1f} %</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="46"/>
        <source>max</source>
        <translation>maximum</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="47"/>
        <source>median</source>
        <translation>médiane</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="48"/>
        <source>mean</source>
        <translation>moyenne</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="49"/>
        <source>Estimate height maps</source>
        <translation>Estimer les cartes de hauteurs</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="50"/>
        <source>DSM</source>
        <translation>MNS</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="52"/>
        <source>Fuse height maps</source>
        <translation>Fusionner les cartes de hauteurs</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="55"/>
        <source>Height maps folder</source>
        <translation>Dossier des cartes de hauteurs</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="56"/>
        <source>Height maps</source>
        <translation>Cartes de hauteurs</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="57"/>
        <source>Confidences</source>
        <translation>Confiances</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="59"/>
        <source>Height maps (with RPCs)</source>
        <translation>Cartes de hauteurs (avec RPC)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="60"/>
        <source>Confidences (same order, optional)</source>
        <translation>Confiances (même ordre, facultatif)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="62"/>
        <source>DSM resolution (m)</source>
        <translation>Résolution du MNS (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="63"/>
        <source>Output CRS (optional)</source>
        <translation>SCR de sortie (facultatif)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="64"/>
        <source>Aggregation</source>
        <translation>Agrégation</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="65"/>
        <source>Consistent with at least (other views)</source>
        <translation>Cohérent avec au moins (autres vues)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="66"/>
        <source>Minimum confidence (optional; default the matcher&apos;s)</source>
        <translation>Confiance minimale (facultatif ; par défaut celle de l'apparieur)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="67"/>
        <source>Point cloud (LAS)</source>
        <translation>Nuage de points (LAS)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="68"/>
        <source>LAS files (*.las)</source>
        <translation>Fichiers LAS (*.las)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="69"/>
        <source>TC-SatMVS</source>
        <translation>TC-SatMVS</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="70"/>
        <source>Reconstruct DSM from views</source>
        <translation>Reconstruire un MNS à partir des vues</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="73"/>
        <source>Fill holes up to (cells; 0 = no interpolation)</source>
        <translation>Combler les trous jusqu'à (cellules ; 0 = pas d'interpolation)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="72"/>
        <source>Canceled: no DSM was written</source>
        <translation>Annulé : aucun MNS n'a été écrit</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="74"/>
        <source>{} points, {:.1f}% of the DSM cells valid, {} at {:.2f} m</source>
        <translation>{} points, {:.1f} % des cellules du MNS valides, {} à {:.2f} m</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="75"/>
        <source>RPC footprint</source>
        <translation>Emprise RPC</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="76"/>
        <source>Outline of an image on the ground, intersected with the ellipsoid-height surface HEIGHT through the image's RPC camera model.&lt;br&gt;&lt;br&gt;&lt;b&gt;Input image&lt;/b&gt;: a raster with an RPC (GeoTIFF RPC tag, .RPB or _RPC.TXT sidecar, NITF RPC00B).&lt;br&gt;&lt;b&gt;RPC file&lt;/b&gt; (optional): read the RPC from this file instead (.RPB, _RPC.TXT, WHU-TLC .rpc, Pléiades/SPOT DIMAP RPC .XML).&lt;br&gt;&lt;b&gt;Height&lt;/b&gt; (metres above the WGS84 ellipsoid, optional): default HEIGHT_OFF of the RPC.&lt;br&gt;&lt;b&gt;Output&lt;/b&gt;: one polygon in EPSG:4326 along the outer pixel corners, with the file, the height and the viewing angles at the image centre (zenith 0° = nadir; azimuth of the direction towards the satellite, degrees clockwise from north).</source>
        <translation>Contour d'une image au sol, intersecté avec la surface de hauteur ellipsoïdale HEIGHT, par le modèle de caméra RPC de l'image.&lt;br&gt;&lt;br&gt;&lt;b&gt;Image d'entrée&lt;/b&gt; : un raster avec un RPC (balise RPC GeoTIFF, fichier annexe .RPB ou _RPC.TXT, NITF RPC00B).&lt;br&gt;&lt;b&gt;Fichier RPC&lt;/b&gt; (facultatif) : lire le RPC dans ce fichier à la place (.RPB, _RPC.TXT, .rpc WHU-TLC, .XML RPC DIMAP Pléiades/SPOT).&lt;br&gt;&lt;b&gt;Hauteur&lt;/b&gt; (mètres au-dessus de l'ellipsoïde WGS84, facultatif) : par défaut HEIGHT_OFF du RPC.&lt;br&gt;&lt;b&gt;Sortie&lt;/b&gt; : un polygone en EPSG:4326 suivant les coins extérieurs des pixels, avec le fichier, la hauteur et les angles de visée au centre de l'image (zénith 0° = nadir ; azimut de la direction vers le satellite, en degrés dans le sens horaire depuis le nord).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="77"/>
        <source>Input image with RPC</source>
        <translation>Image d'entrée avec RPC</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="78"/>
        <source>RPC file (overrides the image&apos;s RPC)</source>
        <translation>Fichier RPC (remplace le RPC de l'image)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="79"/>
        <source>Height above the ellipsoid (m); default HEIGHT_OFF</source>
        <translation>Hauteur au-dessus de l'ellipsoïde (m) ; par défaut HEIGHT_OFF</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="80"/>
        <source>Footprint</source>
        <translation>Emprise</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="81"/>
        <source>Height {:.1f} m lies outside the RPC&apos;s validity range [{:.1f}, {:.1f}] m</source>
        <translation>La hauteur {:.1f} m est hors du domaine de validité du RPC [{:.1f}, {:.1f}] m</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="82"/>
        <source>Layer &apos;{}&apos;: the RPC could not be inverted along the image border at {:.1f} m</source>
        <translation>Couche « {} » : le RPC n'a pas pu être inversé le long du bord de l'image à {:.1f} m</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="83"/>
        <source>RPC project points</source>
        <translation>Projeter des points par RPC</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="84"/>
        <source>Ground to image (adds col, row, in_image)</source>
        <translation>Sol vers image (ajoute col, row, in_image)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="85"/>
        <source>Image to ground (adds lon, lat, height)</source>
        <translation>Image vers sol (ajoute lon, lat, height)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="86"/>
        <source>Pixel centre: (0, 0) is the centre of the top-left pixel (RPC)</source>
        <translation>Centre de pixel : (0, 0) est le centre du pixel en haut à gauche (RPC)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="87"/>
        <source>Pixel corner: (0, 0) is the top-left corner of the image (GDAL)</source>
        <translation>Coin de pixel : (0, 0) est le coin en haut à gauche de l'image (GDAL)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="88"/>
        <source>Projects points through an image&apos;s RPC camera model.&lt;br&gt;&lt;br&gt;&lt;b&gt;Ground to image&lt;/b&gt;: points in any CRS, with a height (metres above the WGS84 ellipsoid) from HEIGHT_FIELD or the constant HEIGHT (default HEIGHT_OFF), get the image coordinates &lt;i&gt;col&lt;/i&gt; (sample, to the right) and &lt;i&gt;row&lt;/i&gt; (line, down) in pixels, and &lt;i&gt;in_image&lt;/i&gt;. Field names that exist in the input get a suffix (col_2).&lt;br&gt;&lt;b&gt;Image to ground&lt;/b&gt;: image coordinates from COL_FIELD / ROW_FIELD (default: the point geometry&apos;s x and y) at the height from HEIGHT_FIELD or HEIGHT are localized to WGS84; the output points are in EPSG:4326 with &lt;i&gt;lon&lt;/i&gt;, &lt;i&gt;lat&lt;/i&gt; (degrees) and &lt;i&gt;height&lt;/i&gt; (m).&lt;br&gt;&lt;b&gt;Pixel convention&lt;/b&gt;: RPC centre convention by default; the corner convention equals the centre convention + 0.5 px on both axes.&lt;br&gt;&lt;b&gt;RPC file&lt;/b&gt; (optional) overrides the image&apos;s own RPC (.RPB, _RPC.TXT, WHU-TLC .rpc, DIMAP .XML).</source>
        <translation>Projette des points par le modèle de caméra RPC d'une image.&lt;br&gt;&lt;br&gt;&lt;b&gt;Sol vers image&lt;/b&gt; : des points dans n'importe quel SCR, avec une hauteur (mètres au-dessus de l'ellipsoïde WGS84) lue dans HEIGHT_FIELD ou la constante HEIGHT (par défaut HEIGHT_OFF), reçoivent les coordonnées image &lt;i&gt;col&lt;/i&gt; (colonne, vers la droite) et &lt;i&gt;row&lt;/i&gt; (ligne, vers le bas) en pixels, et &lt;i&gt;in_image&lt;/i&gt;. Les noms de champs déjà présents reçoivent un suffixe (col_2).&lt;br&gt;&lt;b&gt;Image vers sol&lt;/b&gt; : les coordonnées image de COL_FIELD / ROW_FIELD (par défaut x et y de la géométrie) à la hauteur de HEIGHT_FIELD ou HEIGHT sont localisées en WGS84 ; les points de sortie sont en EPSG:4326 avec &lt;i&gt;lon&lt;/i&gt;, &lt;i&gt;lat&lt;/i&gt; (degrés) et &lt;i&gt;height&lt;/i&gt; (m).&lt;br&gt;&lt;b&gt;Convention de pixel&lt;/b&gt; : centre (RPC) par défaut ; la convention du coin égale celle du centre + 0,5 px sur les deux axes.&lt;br&gt;&lt;b&gt;Fichier RPC&lt;/b&gt; (facultatif) : remplace le RPC propre à l'image (.RPB, _RPC.TXT, .rpc WHU-TLC, .XML DIMAP).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="89"/>
        <source>Points</source>
        <translation>Points</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="90"/>
        <source>Image with RPC</source>
        <translation>Image avec RPC</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="91"/>
        <source>Direction</source>
        <translation>Sens</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="92"/>
        <source>Height field (m above the ellipsoid)</source>
        <translation>Champ de hauteur (m au-dessus de l'ellipsoïde)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="93"/>
        <source>Constant height (m); default HEIGHT_OFF</source>
        <translation>Hauteur constante (m) ; par défaut HEIGHT_OFF</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="94"/>
        <source>Column field (image to ground; default geometry x)</source>
        <translation>Champ de colonne (image vers sol ; par défaut x de la géométrie)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="95"/>
        <source>Row field (image to ground; default geometry y)</source>
        <translation>Champ de ligne (image vers sol ; par défaut y de la géométrie)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="96"/>
        <source>Pixel convention</source>
        <translation>Convention de pixel</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="97"/>
        <source>Projected points</source>
        <translation>Points projetés</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="98"/>
        <source>{} point(s) had no valid image coordinates or height and have no geometry</source>
        <translation>{} point(s) sans coordonnées image ou hauteur valides n'ont pas de géométrie</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="99"/>
        <source>{}: the input has no field &apos;{}&apos;</source>
        <translation>{} : l'entrée n'a pas de champ « {} »</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="100"/>
        <source>Field &apos;{}&apos; exists in the input: writing &apos;{}&apos;</source>
        <translation>Le champ « {} » existe dans l'entrée : écriture de « {} »</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="101"/>
        <source>hills</source>
        <translation>collines</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="102"/>
        <source>mountains</source>
        <translation>montagnes</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="103"/>
        <source>urban</source>
        <translation>urbain</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="104"/>
        <source>mixed</source>
        <translation>mixte</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="105"/>
        <source>Synthetic multi-view scene</source>
        <translation>Scène multivue synthétique</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="106"/>
        <source>Data</source>
        <translation>Données</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="107"/>
        <source>Generates a multi-view satellite scene with exact ground truth: a world on a UTM grid of GSD/2 (fractal terrain with ridges and valleys, water, roads, buildings 5-80 m tall with flat and gabled roofs and courtyards, trees), pushbroom views from a 500 km orbit (forward +22°, nadir, backward −22° as ZY-3, then cross-track views) rendered by ray casting with true occlusion, sun shading and cast shadows, blur and noise, 16-bit; an RPC fitted to each view's physical camera (residuals in scene.json).&lt;br&gt;&lt;br&gt;&lt;b&gt;Seed&lt;/b&gt;: the same seed and parameters give byte-identical files.&lt;br&gt;&lt;b&gt;Width / Height&lt;/b&gt;: size of every view in pixels.&lt;br&gt;&lt;b&gt;Terrain&lt;/b&gt;: hills, mountains, urban or mixed.&lt;br&gt;&lt;b&gt;Views&lt;/b&gt;: number of views (2 or more).&lt;br&gt;&lt;b&gt;GSD&lt;/b&gt;: ground sampling distance at nadir, metres (2.1 m as ZY-3).&lt;br&gt;&lt;b&gt;Output folder&lt;/b&gt; (new or empty): view_i.tif, height_i.tif (height seen by each pixel, image geometry, nodata where no other view sees it), mask_i.tif (0 none, 1 steep, 2 smooth), visibility_i.tif (how many other views see the point), dsm.tif, classes.tif, scene.json, preview.png.</source>
        <translation>Génère une scène satellite multivue avec une vérité terrain exacte : un monde sur une grille UTM de GSD/2 (relief fractal avec crêtes et vallées, eau, routes, bâtiments de 5 à 80 m à toits plats ou à deux pans et cours intérieures, arbres), des vues push-broom depuis une orbite de 500 km (avant +22°, nadir, arrière −22° comme ZY-3, puis des vues latérales) rendues par lancer de rayons avec occultations réelles, ombrage solaire et ombres portées, flou et bruit, en 16 bits ; un RPC ajusté à la caméra physique de chaque vue (résidus dans scene.json).&lt;br&gt;&lt;br&gt;&lt;b&gt;Graine&lt;/b&gt; : la même graine et les mêmes paramètres donnent des fichiers identiques à l'octet près.&lt;br&gt;&lt;b&gt;Largeur / Hauteur&lt;/b&gt; : taille de chaque vue en pixels.&lt;br&gt;&lt;b&gt;Relief&lt;/b&gt; : collines, montagnes, urbain ou mixte.&lt;br&gt;&lt;b&gt;Vues&lt;/b&gt; : nombre de vues (2 ou plus).&lt;br&gt;&lt;b&gt;GSD&lt;/b&gt; : distance d'échantillonnage au sol au nadir, en mètres (2,1 m comme ZY-3).&lt;br&gt;&lt;b&gt;Dossier de sortie&lt;/b&gt; (nouveau ou vide) : view_i.tif, height_i.tif (hauteur vue par chaque pixel, géométrie image, nodata là où aucune autre vue ne la voit), mask_i.tif (0 aucun, 1 pente forte, 2 lisse), visibility_i.tif (combien d'autres vues voient le point), dsm.tif, classes.tif, scene.json, preview.png.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="109"/>
        <source>Seed</source>
        <translation>Graine</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="110"/>
        <source>Width (pixels)</source>
        <translation>Largeur (pixels)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="111"/>
        <source>Height (pixels)</source>
        <translation>Hauteur (pixels)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="112"/>
        <source>Terrain</source>
        <translation>Relief</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="113"/>
        <source>Views</source>
        <translation>Vues</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="114"/>
        <source>Ground sampling distance at nadir (m)</source>
        <translation>Distance d'échantillonnage au sol au nadir (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="115"/>
        <source>Output folder</source>
        <translation>Dossier de sortie</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="116"/>
        <source>Ground-truth DSM</source>
        <translation>MNS de vérité terrain</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="108"/>
        <source>Canceled: no scene was written</source>
        <translation>Annulé : aucune scène n'a été écrite</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="117"/>
        <source>Synthetic DSM</source>
        <translation>MNS synthétique</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="118"/>
        <source>{}: pitch {:+.1f}°, roll {:+.1f}°, RPC fit RMS {:.1e} px, max {:.1e} px</source>
        <translation>{} : tangage {:+.1f}°, roulis {:+.1f}°, ajustement RPC RMS {:.1e} px, max {:.1e} px</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="119"/>
        <source>Train TC-SatMVS network</source>
        <translation>Entraîner le réseau TC-SatMVS</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="120"/>
        <source>Network</source>
        <translation>Réseau</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="122"/>
        <source>Training data (WHU-TLC-format folder)</source>
        <translation>Données d'entraînement (dossier au format WHU-TLC)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="123"/>
        <source>Epochs</source>
        <translation>Époques</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="124"/>
        <source>Learning rate</source>
        <translation>Taux d'apprentissage</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="125"/>
        <source>Iterations per epoch (0 = all samples)</source>
        <translation>Itérations par époque (0 = tous les échantillons)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="126"/>
        <source>Crop rows (0 = whole sample)</source>
        <translation>Lignes de recadrage (0 = tout l'échantillon)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="127"/>
        <source>Crop columns (0 = whole sample)</source>
        <translation>Colonnes de recadrage (0 = tout l'échantillon)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="128"/>
        <source>Validation samples per epoch (0 = all)</source>
        <translation>Échantillons de validation par époque (0 = tous)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="129"/>
        <source>Random seed</source>
        <translation>Graine aléatoire</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="130"/>
        <source>Device</source>
        <translation>Périphérique</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="136"/>
        <source>Resume from the output folder&apos;s checkpoint</source>
        <translation>Reprendre depuis le point de reprise du dossier de sortie</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="137"/>
        <source>Training run folder</source>
        <translation>Dossier de l'entraînement</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="138"/>
        <source>Best weights</source>
        <translation>Meilleurs poids</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="139"/>
        <source>Training log (CSV)</source>
        <translation>Journal d'entraînement (CSV)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="140"/>
        <source>Give both crop rows and crop columns, or neither</source>
        <translation>Donnez à la fois les lignes et les colonnes de recadrage, ou aucune des deux</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="141"/>
        <source>Canceled: the checkpoint of the last finished epoch is kept</source>
        <translation>Annulé : le point de reprise de la dernière époque terminée est conservé</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="143"/>
        <source>epoch {}: loss {:.3f}, validation MAE {}</source>
        <translation>époque {} : perte {:.3f}, MAE de validation {}</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="144"/>
        <source>GCCC (classical, no weights)</source>
        <translation>GCCC (classique, sans poids)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="145"/>
        <source>TC-SatMVS (network)</source>
        <translation>TC-SatMVS (réseau)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="147"/>
        <source>auto</source>
        <translation>auto</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="148"/>
        <source>cpu</source>
        <translation>cpu</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="149"/>
        <source>cuda</source>
        <translation>cuda</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="150"/>
        <source>Views (rasters with RPCs)</source>
        <translation>Vues (rasters avec RPC)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="151"/>
        <source>Reference view (optional)</source>
        <translation>Vue de référence (facultatif)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="152"/>
        <source>Matcher</source>
        <translation>Apparieur</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="153"/>
        <source>Network weights (optional; default the shipped model)</source>
        <translation>Poids du réseau (facultatif ; par défaut le modèle livré)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="154"/>
        <source>Minimum height (m)</source>
        <translation>Hauteur minimale (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="155"/>
        <source>Maximum height (m)</source>
        <translation>Hauteur maximale (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="159"/>
        <source>Maximum memory (GB)</source>
        <translation>Mémoire maximale (Go)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="160"/>
        <source>At least two views are needed, got {}</source>
        <translation>Il faut au moins deux vues, {} fournie(s)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="16"/>
        <source>MAE (m)</source>
        <translation>MAE (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="17"/>
        <source>RMSE (m)</source>
        <translation>RMSE (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="18"/>
        <source>Share within 2.5 m (0-1)</source>
        <translation>Part à moins de 2,5 m (0-1)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="19"/>
        <source>Share within 7.5 m (0-1)</source>
        <translation>Part à moins de 7,5 m (0-1)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="20"/>
        <source>Completeness (0-1)</source>
        <translation>Complétude (0-1)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="21"/>
        <source>Bias (m)</source>
        <translation>Biais (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="22"/>
        <source>NMAD (m)</source>
        <translation>NMAD (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="23"/>
        <source>LE90 (m)</source>
        <translation>LE90 (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="44"/>
        <source>{}, co-registered</source>
        <translation>{}, après co-recalage</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="45"/>
        <source>Shift {} (m)</source>
        <translation>Décalage {} (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="131"/>
        <source>Start from weights (optional: fine-tuning)</source>
        <translation>Partir de poids (facultatif : affinage)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="54"/>
        <source>Canceled: no height map was written</source>
        <translation>Annulé : aucune carte de hauteurs n'a été écrite</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="121"/>
        <source>Trains the TC-SatMVS network (Zhao et al. 2024) on a folder in the WHU-TLC layout (train/ and, for validation, test/ with image/{0,1,2}, rpc/{0,1,2}, height/{0,1,2}; real WHU-TLC or the synthetic exporter's). The paper's recipe: RMSprop, learning rate 1e-3, 25 epochs, halved after epochs 6, 8 and 12, batch 1, loss 0.5 L1 + 2 L2 (Eq. 10–11). Every epoch is validated (MAE, RMSE, &amp;lt; 2.5 m, &amp;lt; 7.5 m of the height maps) and logged to log.csv, log.json and curves.png in the output folder; best.pt and last.pt are weights for the MODEL parameter of 'Reconstruct DSM from views'; checkpoint.pt lets a run resume. &lt;br&gt;&lt;br&gt;&lt;b&gt;Iterations per epoch&lt;/b&gt;: 0 = the whole train split. &lt;b&gt;Crop rows / cols&lt;/b&gt;: a random reference window per sample (0 = the whole 384 x 768 sample; 128 x 256 makes CPU training practical). &lt;b&gt;Validation samples&lt;/b&gt;: 0 = the whole test split. &lt;b&gt;Start from weights&lt;/b&gt;: fine-tune a .pt file (the shipped model, or your own) instead of starting from random weights. Canceling stops after the current iteration and keeps the last epoch's checkpoint. &lt;br&gt;&lt;br&gt;&lt;b&gt;Real views (optional)&lt;/b&gt;: two or more images of one scene of your own, with RPCs and no reference DSM, and their &lt;b&gt;height range&lt;/b&gt; (required with them): every iteration then adds a window of them with a photometric loss (each source warped onto the reference at the predicted heights must look like it: SSIM and L1, both stages, edge-aware smoothness), weighted by &lt;b&gt;Real-view loss weight&lt;/b&gt;, beside the labelled sample. This adapts the network to real imagery; validation still uses the labelled test split, and log.csv gains train_selfsup and val_photometric. Needs PyTorch; a CUDA GPU is used when present (DEVICE auto).</source>
        <translation>Entraîne le réseau TC-SatMVS (Zhao et al. 2024) sur un dossier au format WHU-TLC (train/ et, pour la validation, test/ avec image/{0,1,2}, rpc/{0,1,2}, height/{0,1,2} ; WHU-TLC réel ou celui de l'exportateur synthétique). La recette de l'article : RMSprop, taux d'apprentissage 1e-3, 25 époques, divisé par deux après les époques 6, 8 et 12, lot de 1, perte 0,5 L1 + 2 L2 (éq. 10–11). Chaque époque est validée (MAE, RMSE, &amp;lt; 2,5 m, &amp;lt; 7,5 m des cartes de hauteurs) et journalisée dans log.csv, log.json et curves.png du dossier de sortie ; best.pt et last.pt sont des poids pour le paramètre MODEL de « Reconstruire un MNS à partir des vues » ; checkpoint.pt permet de reprendre un entraînement. &lt;br&gt;&lt;br&gt;&lt;b&gt;Itérations par époque&lt;/b&gt; : 0 = tout le jeu d'entraînement. &lt;b&gt;Lignes / colonnes de recadrage&lt;/b&gt; : une fenêtre de référence aléatoire par échantillon (0 = tout l'échantillon 384 x 768 ; 128 x 256 rend l'entraînement sur CPU praticable). &lt;b&gt;Échantillons de validation&lt;/b&gt; : 0 = tout le jeu de test. &lt;b&gt;Partir de poids&lt;/b&gt; : affiner un fichier .pt (le modèle livré, ou le vôtre) au lieu de partir de poids aléatoires. L'annulation s'arrête après l'itération en cours et garde le point de reprise de la dernière époque. &lt;br&gt;&lt;br&gt;&lt;b&gt;Vues réelles (facultatif)&lt;/b&gt; : deux images ou plus d'une scène à vous, avec leurs RPC et sans MNS de référence, et leur &lt;b&gt;intervalle de hauteurs&lt;/b&gt; (obligatoire avec elles) : chaque itération ajoute alors une fenêtre de ces vues avec une perte photométrique (chaque source, projetée sur la référence aux hauteurs prédites, doit lui ressembler : SSIM et L1, les deux étapes, lissage sensible aux contours), pondérée par le &lt;b&gt;poids de la perte des vues réelles&lt;/b&gt;, à côté de l'échantillon étiqueté. Cela adapte le réseau à l'imagerie réelle ; la validation utilise toujours le jeu de test étiqueté, et log.csv gagne train_selfsup et val_photometric. Nécessite PyTorch ; un GPU CUDA est utilisé s'il est présent (DEVICE auto).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="132"/>
        <source>Real views of one scene, unlabelled (optional: self-supervised)</source>
        <translation>Vues réelles d'une scène, sans vérité terrain (facultatif : auto-supervisé)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="133"/>
        <source>Real views: minimum height (m)</source>
        <translation>Vues réelles : hauteur minimale (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="134"/>
        <source>Real views: maximum height (m)</source>
        <translation>Vues réelles : hauteur maximale (m)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="135"/>
        <source>Real-view loss weight</source>
        <translation>Poids de la perte des vues réelles</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="142"/>
        <source>Real views need their height range: give both the minimum and the maximum height</source>
        <translation>Les vues réelles exigent leur intervalle de hauteurs : donnez la hauteur minimale et la hauteur maximale</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="146"/>
        <source>Automatic (the better matcher for the views&apos; ground sampling distance)</source>
        <translation>Automatique (le meilleur apparieur pour le GSD des vues)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="156"/>
        <source>Adapt the network to these views first (iterations; 0 = no)</source>
        <translation>Adapter d'abord le réseau à ces vues (itérations ; 0 = non)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="157"/>
        <source>Adapted network weights</source>
        <translation>Poids du réseau adapté</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="158"/>
        <source>Network weights (*.pt)</source>
        <translation>Poids du réseau (*.pt)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="51"/>
        <source>The first half of 'Reconstruct DSM from views': every view serves as reference in turn and gets a height map (metres above the ellipsoid, image geometry, the view's RPC attached) and a confidence raster (TC-SatMVS: probability mass near the estimate, 0 to 1; GCCC: best SNCC, −1 to 1), and with TC-SatMVS a σ raster (the spread of the height probabilities, metres, Eq. 8). Inspect or edit them, then run 'Fuse height maps' (its minimum confidence defaults to the matcher's, read from heightmaps.json). Parameters as in 'Reconstruct DSM from views'. Needs PyTorch.</source>
        <translation>La première moitié de « Reconstruire un MNS à partir des vues » : chaque vue sert tour à tour de référence et reçoit une carte de hauteurs (mètres au-dessus de l'ellipsoïde, géométrie image, avec le RPC de la vue) et un raster de confiance (TC-SatMVS : masse de probabilité près de l'estimation, de 0 à 1 ; GCCC : meilleur SNCC, de −1 à 1), et avec TC-SatMVS un raster σ (la dispersion des probabilités de hauteur, en mètres, éq. 8). Examinez-les ou modifiez-les, puis lancez « Fusionner les cartes de hauteurs » (sa confiance minimale vaut par défaut celle de l'apparieur, lue dans heightmaps.json). Paramètres comme dans « Reconstruire un MNS à partir des vues ». Nécessite PyTorch.</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="53"/>
        <source>The second half of 'Reconstruct DSM from views': height maps in image geometry (each with its view's RPC, as 'Estimate height maps' writes them) are checked for geometric consistency (reprojection &amp;lt; 1 px, height difference &amp;lt; 2 m, with MIN_VIEWS other maps), turned into points and rasterized (maximum per cell by default, as Zhao et al. 2024; median or mean). Confidence rasters are optional (pixels below MIN_CONFIDENCE are dropped; default the matcher's threshold recorded in heightmaps.json beside the maps, else 0.5). With TC-SatMVS's σ rasters (SIGMAS, optional) the filter is uncertainty-aware, as in 'Reconstruct DSM from views': a pixel no other map agrees with is kept at its own height when its σ is at most 4 GSD and no other map's height lies beyond max(2 m, 1.5 σ) of it.</source>
        <translation>La seconde moitié de « Reconstruire un MNS à partir des vues » : les cartes de hauteurs en géométrie image (chacune avec le RPC de sa vue, telles que « Estimer les cartes de hauteurs » les écrit) sont contrôlées en cohérence géométrique (reprojection &amp;lt; 1 px, écart de hauteur &amp;lt; 2 m, avec MIN_VIEWS autres cartes), converties en points et rastérisées (maximum par cellule par défaut, comme Zhao et al. 2024 ; médiane ou moyenne). Les rasters de confiance sont facultatifs (les pixels sous MIN_CONFIDENCE sont écartés ; par défaut le seuil de l'apparieur noté dans heightmaps.json à côté des cartes, sinon 0,5). Avec les rasters σ de TC-SatMVS (SIGMAS, facultatifs) le filtre tient compte de l'incertitude, comme dans « Reconstruire un MNS à partir des vues » : un pixel qu'aucune autre carte ne confirme est gardé à sa propre hauteur si son σ vaut au plus 4 GSD et si la hauteur d'aucune autre carte ne s'en écarte de plus de max(2 m, 1,5 σ).</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="58"/>
        <source>Height σ (TC-SatMVS)</source>
        <translation>σ de hauteur (TC-SatMVS)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="61"/>
        <source>Height σ rasters (same order, optional)</source>
        <translation>Rasters σ de hauteur (même ordre, facultatif)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="71"/>
        <source>Turns two or more satellite images with RPC camera models into a DSM. Every view serves as reference in turn and gets a height map, tile by tile (384 x 768 pixels, 5% overlap), from one of two matchers (by default the one the benchmarks found better for the views' ground sampling distance: TC-SatMVS from 1 m, GCCC below; see the README). &lt;b&gt;TC-SatMVS&lt;/b&gt; (Zhao et al. 2024): a two-stage network — features with contextual attention, RPC warping of the source features onto 32 height planes over the whole range at 1/4 resolution, a variance cost volume (Eq. 6), recurrent GRU regularization, softmax and expectation (Eq. 7), then 16 planes per pixel (the paper's 8 in training) within ±1.5 σ of that estimate (Eq. 8–9) at full resolution; its confidence is the probability mass near the estimate. &lt;b&gt;GCCC&lt;/b&gt; (after SAT-PP, no weights): for every pixel and height hypothesis, projection into all other views through the RPCs, NCC averaged over views in windows spanning about 4.5 m on the ground (5 x 5 pixels at 2.1 m GSD, 9 x 9 at 0.5 m), coarse to fine over 3 pyramid levels, parabolic refinement. A median of the height maps over about 2.5 m of ground (none at 2.1 m, 5 x 5 at 0.5 m) removes pixel noise; heights consistent between views (reprojection &amp;lt; 1 px, height difference &amp;lt; 2 m; with TC-SatMVS also a pixel no other view agrees with whose height σ is at most 4 GSD and that no other view's height contradicts beyond max(2 m, 1.5 σ), at its own height) become points in the output CRS, rasterized with the maximum per cell as the paper does (section 2.5); cells without points are nodata.&lt;br&gt;&lt;br&gt;&lt;b&gt;Views&lt;/b&gt;: rasters with RPCs (repeat INPUTS on the command line). &lt;b&gt;Reference&lt;/b&gt;: default the most nadir view. &lt;b&gt;Matcher&lt;/b&gt;: 0 GCCC, 1 TC-SatMVS, 2 automatic (the default: TC-SatMVS when the reference view's GSD is at least the one the shipped weights' card names, 1 m, or 0.45 m when the network is adapted to the views (below), and PyTorch and the weights are there; else GCCC). &lt;b&gt;Network weights&lt;/b&gt;: a .pt file from 'Train TC-SatMVS network' (default: the shipped model, trained on synthetic scenes). &lt;b&gt;Device&lt;/b&gt;: auto (CUDA when PyTorch sees a GPU), cpu, cuda. &lt;b&gt;Height min / max&lt;/b&gt; (m, ellipsoidal): default HEIGHT_OFF ± HEIGHT_SCALE intersected over views. &lt;b&gt;Resolution&lt;/b&gt; (m): default 2.5 x the reference's GSD. &lt;b&gt;CRS&lt;/b&gt;: default the UTM zone of the scene centre. &lt;b&gt;Max memory&lt;/b&gt; (GB, default 4) bounds the tile size. &lt;b&gt;Fill holes&lt;/b&gt; (cells, default 0 = no interpolation). &lt;b&gt;Adapt the network&lt;/b&gt; (iterations, default 0 = no; TC-SatMVS only): before matching, fine-tune the network on random windows of these views, self-supervised (each source warped onto the reference at the predicted heights must look like it; no reference heights needed); 300 iterations take about 8 minutes on a 2-core CPU (100 about 3) and made the height maps more complete and more consistent across views on real and synthetic scenes (see the README; at 2 m GSD 100 did as well as 300); the adapted weights can be saved and given as &lt;b&gt;Network weights&lt;/b&gt; for more of the same scene. Optional outputs: a LAS point cloud and a folder of per-view height, confidence and fused rasters (image geometry, RPC attached); a JSON summary is written beside the DSM. Both matchers need PyTorch.</source>
        <translation>Transforme deux images satellite ou plus, avec leurs modèles de caméra RPC, en un MNS. Chaque vue sert tour à tour de référence et reçoit une carte de hauteurs, tuile par tuile (384 x 768 pixels, 5 % de recouvrement), de l'un des deux apparieurs (par défaut celui que les mesures ont trouvé meilleur pour le GSD des vues : TC-SatMVS à partir de 1 m, GCCC en dessous ; voir le README). &lt;b&gt;TC-SatMVS&lt;/b&gt; (Zhao et al. 2024) : un réseau à deux étages — caractéristiques avec attention contextuelle, déformation RPC des caractéristiques des vues sources sur 32 plans de hauteur couvrant tout l'intervalle à 1/4 de résolution, volume de coût par variance (éq. 6), régularisation récurrente par GRU, softmax et espérance (éq. 7), puis 16 plans par pixel (8 à l'entraînement, comme dans l'article) dans ±1,5 σ de cette estimation (éq. 8–9) à pleine résolution ; sa confiance est la masse de probabilité près de l'estimation. &lt;b&gt;GCCC&lt;/b&gt; (d'après SAT-PP, sans poids) : pour chaque pixel et chaque hypothèse de hauteur, projection dans toutes les autres vues par les RPC, NCC moyennée sur les vues dans des fenêtres couvrant environ 4,5 m au sol (5 x 5 pixels à 2,1 m de GSD, 9 x 9 à 0,5 m), du grossier au fin sur 3 niveaux de pyramide, affinage parabolique. Une médiane des cartes de hauteurs sur environ 2,5 m au sol (aucune à 2,1 m, 5 x 5 à 0,5 m) supprime le bruit de pixel ; les hauteurs cohérentes entre vues (reprojection &amp;lt; 1 px, écart de hauteur &amp;lt; 2 m ; avec TC-SatMVS aussi un pixel qu'aucune autre vue ne confirme, dont le σ de hauteur vaut au plus 4 GSD et que la hauteur d'aucune autre vue ne contredit au-delà de max(2 m, 1,5 σ), à sa propre hauteur) deviennent des points dans le SCR de sortie, rastérisés avec le maximum par cellule comme dans l'article (section 2.5) ; les cellules sans point sont nodata.&lt;br&gt;&lt;br&gt;&lt;b&gt;Vues&lt;/b&gt; : rasters avec RPC (répétez INPUTS en ligne de commande). &lt;b&gt;Référence&lt;/b&gt; : par défaut la vue la plus proche du nadir. &lt;b&gt;Apparieur&lt;/b&gt; : 0 GCCC, 1 TC-SatMVS, 2 automatique (par défaut : TC-SatMVS quand le GSD de la vue de référence atteint celui qu'indique la fiche des poids livrés, 1 m, ou 0,45 m quand le réseau est adapté aux vues (ci-dessous), et que PyTorch et les poids sont présents ; sinon GCCC). &lt;b&gt;Poids du réseau&lt;/b&gt; : un fichier .pt issu de « Entraîner le réseau TC-SatMVS » (par défaut : le modèle livré, entraîné sur des scènes synthétiques). &lt;b&gt;Périphérique&lt;/b&gt; : auto (CUDA si PyTorch voit un GPU), cpu, cuda. &lt;b&gt;Hauteur min / max&lt;/b&gt; (m, ellipsoïdales) : par défaut HEIGHT_OFF ± HEIGHT_SCALE, intersectés sur les vues. &lt;b&gt;Résolution&lt;/b&gt; (m) : par défaut 2,5 x le GSD de la référence. &lt;b&gt;SCR&lt;/b&gt; : par défaut la zone UTM du centre de la scène. &lt;b&gt;Mémoire max&lt;/b&gt; (Go, 4 par défaut) borne la taille des tuiles. &lt;b&gt;Combler les trous&lt;/b&gt; (cellules, 0 par défaut = pas d'interpolation). &lt;b&gt;Adapter le réseau&lt;/b&gt; (itérations, 0 par défaut = non ; TC-SatMVS seulement) : avant l'appariement, affine le réseau sur des fenêtres aléatoires de ces vues, de façon auto-supervisée (chaque source, projetée sur la référence aux hauteurs prédites, doit lui ressembler ; aucune hauteur de référence n'est nécessaire) ; 300 itérations prennent environ 8 minutes sur un CPU à 2 cœurs (100 environ 3) et ont rendu les cartes de hauteur plus complètes et plus cohérentes entre vues sur des scènes réelles et synthétiques (voir le README ; à 2 m de GSD, 100 ont fait aussi bien que 300) ; les poids adaptés peuvent être enregistrés et donnés comme &lt;b&gt;Poids du réseau&lt;/b&gt; pour d'autres parties de la même scène. Sorties facultatives : un nuage de points LAS et un dossier de rasters de hauteur, de confiance et fusionnés par vue (géométrie image, RPC joint) ; un résumé JSON est écrit à côté du MNS. Les deux apparieurs nécessitent PyTorch.</translation>
    </message>
</context>
</TS>
