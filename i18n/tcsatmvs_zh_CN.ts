<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>TCSatMVS</name>
    <message>
        <location filename="../build/i18n/strings.py" line="3"/>
        <source>RPC geometry</source>
        <translation>RPC 几何</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="4"/>
        <source>This algorithm needs PyTorch, which the Python of this QGIS ({}) cannot import. Install it with: {} (or run &apos;make setup&apos; in the plugin&apos;s checkout; see the README, &apos;Installing PyTorch&apos;).</source>
        <translation>此算法需要 PyTorch，但本 QGIS 的 Python（{}）无法导入它。请用以下命令安装：{}（或在插件源码目录中运行 'make setup'；参见 README 的 'Installing PyTorch' 一节）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="5"/>
        <source>No raster layer given for {}</source>
        <translation>未为 {} 提供栅格图层</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="6"/>
        <source>Layer &apos;{}&apos;: {}</source>
        <translation>图层 '{}'：{}</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="7"/>
        <source>DSM grid (resample the reference)</source>
        <translation>DSM 格网（重采样参考数据）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="8"/>
        <source>Reference grid (resample the DSM)</source>
        <translation>参考格网（重采样 DSM）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="9"/>
        <source>Ellipsoidal heights</source>
        <translation>椭球高</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="10"/>
        <source>EGM96 geoid heights</source>
        <translation>EGM96 大地水准面高</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="11"/>
        <source>EGM2008 geoid heights</source>
        <translation>EGM2008 大地水准面高</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="12"/>
        <source>Bilinear</source>
        <translation>双线性</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="13"/>
        <source>Average</source>
        <translation>平均值</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="14"/>
        <source>Maximum (matches a max-aggregated DSM)</source>
        <translation>最大值（与按最大值聚合的 DSM 一致）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="15"/>
        <source>Median</source>
        <translation>中值</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="24"/>
        <source>DSM accuracy report</source>
        <translation>DSM 精度报告</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="25"/>
        <source>Accuracy</source>
        <translation>精度</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="26"/>
        <source>Compares a DSM with a reference (LiDAR, a national DEM, another pipeline's DSM) on cells valid in both; differences are DSM minus reference, in metres.&lt;br&gt;&lt;br&gt;&lt;b&gt;Figures&lt;/b&gt;: MAE, RMSE, share within 2.5 m and 7.5 m, completeness (valid DSM cells over valid reference cells) after Zhao et al. 2024, Eq. 12-15; mean (bias), median, standard deviation, NMAD (1.4826 · median |d − median d|), LE90, max |d|, shares &amp;lt; 2 m, 2-5 m, &gt; 5 m; per class (optional class raster, integers &gt; 0) and per slope bin of the reference.&lt;br&gt;&lt;b&gt;Co-registration&lt;/b&gt; (default on): the horizontal and vertical shift by Nuth &amp; Kääb (2011), iterated to convergence, is reported in metres (the translation that moves the DSM onto the reference) and applied before the co-registered figures; raw figures are always reported too.&lt;br&gt;&lt;b&gt;Evaluation grid&lt;/b&gt;: the DSM's (the reference is resampled bilinearly, nodata-aware, or by average, maximum or median when it is much finer) or the reference's.&lt;br&gt;&lt;b&gt;Region&lt;/b&gt; (optional raster): only cells whose value is at least REGION_MIN are evaluated (an area of interest; a synthetic scene's coverage.tif with 3 = the tri-view overlap).&lt;br&gt;&lt;b&gt;Vertical datum&lt;/b&gt;: ellipsoidal unless flagged as EGM96 / EGM2008 (PROJ's geoid grids; a clear error when missing).&lt;br&gt;&lt;b&gt;Outputs&lt;/b&gt;: a self-contained HTML report (difference map, histogram, hillshades, error against slope, provenance), a JSON file with every figure (shares as fractions 0-1), an optional difference raster, and the main figures as algorithm outputs.</source>
        <translation>将 DSM 与参考数据（LiDAR、国家级 DEM、其他流程生成的 DSM）在两者均有效的格网上比较；差值为 DSM 减参考，单位米。&lt;br&gt;&lt;br&gt;&lt;b&gt;指标&lt;/b&gt;：MAE、RMSE、误差小于 2.5 m 和 7.5 m 的比例、完整度（DSM 有效格网数与参考有效格网数之比），依据 Zhao 等 2024 的式 12-15；均值（偏差）、中值、标准差、NMAD（1.4826 · 中值 |d − 中值 d|）、LE90、最大 |d|、&amp;lt; 2 m、2-5 m、&gt; 5 m 的比例；按类别（可选类别栅格，整数 &gt; 0）和按参考数据的坡度分级统计。&lt;br&gt;&lt;b&gt;配准&lt;/b&gt;（默认开启）：按 Nuth &amp; Kääb (2011) 迭代至收敛求得的水平与垂直偏移以米为单位报告（将 DSM 移到参考上的平移量），并在计算配准后指标前应用；原始指标也始终报告。&lt;br&gt;&lt;b&gt;评价格网&lt;/b&gt;：DSM 的格网（参考数据按双线性重采样并考虑无数据值，若其分辨率高得多则按平均、最大或中值重采样）或参考数据的格网。&lt;br&gt;&lt;b&gt;区域&lt;/b&gt;（可选栅格）：只评价值不小于 REGION_MIN 的格网（感兴趣区域；合成场景的 coverage.tif 中 3 表示三视重叠区）。&lt;br&gt;&lt;b&gt;高程基准&lt;/b&gt;：默认为椭球高，除非标明 EGM96 / EGM2008（使用 PROJ 的大地水准面格网；缺失时给出明确错误）。&lt;br&gt;&lt;b&gt;输出&lt;/b&gt;：自包含的 HTML 报告（差值图、直方图、晕渲图、误差随坡度变化、数据来源）、含全部指标的 JSON 文件（比例以 0-1 的小数表示）、可选的差值栅格，以及作为算法输出的主要指标。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="27"/>
        <source>DSM to evaluate</source>
        <translation>待评价的 DSM</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="28"/>
        <source>Reference DSM</source>
        <translation>参考 DSM</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="29"/>
        <source>Class raster (optional)</source>
        <translation>类别栅格（可选）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="30"/>
        <source>Region raster (optional: evaluate where value ≥ REGION_MIN)</source>
        <translation>区域栅格（可选：只评价值 ≥ REGION_MIN 处）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="31"/>
        <source>Region minimum value</source>
        <translation>区域最小值</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="32"/>
        <source>Co-register (Nuth &amp; Kääb)</source>
        <translation>配准（Nuth &amp; Kääb）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="33"/>
        <source>Evaluation grid</source>
        <translation>评价格网</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="34"/>
        <source>Reference resampling onto the DSM grid</source>
        <translation>参考数据重采样到 DSM 格网的方法</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="35"/>
        <source>DSM heights</source>
        <translation>DSM 高程</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="36"/>
        <source>Reference heights</source>
        <translation>参考高程</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="37"/>
        <source>HTML report</source>
        <translation>HTML 报告</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="38"/>
        <source>HTML files (*.html)</source>
        <translation>HTML 文件 (*.html)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="39"/>
        <source>JSON figures</source>
        <translation>JSON 指标</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="40"/>
        <source>JSON files (*.json)</source>
        <translation>JSON 文件 (*.json)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="41"/>
        <source>Difference raster (DSM − reference)</source>
        <translation>差值栅格（DSM − 参考）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="42"/>
        <source>Both a DSM and a reference raster are needed</source>
        <translation>需要同时提供 DSM 和参考栅格</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="43"/>
        <source>MAE {:.3f} m, RMSE {:.3f} m, completeness {:.1f}%</source>
        <translation>MAE {:.3f} m，RMSE {:.3f} m，完整度 {:.1f}%</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="46"/>
        <source>max</source>
        <translation>最大值</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="47"/>
        <source>median</source>
        <translation>中值</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="48"/>
        <source>mean</source>
        <translation>均值</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="49"/>
        <source>Estimate height maps</source>
        <translation>估计高度图</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="50"/>
        <source>DSM</source>
        <translation>DSM</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="52"/>
        <source>Fuse height maps</source>
        <translation>融合高度图</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="55"/>
        <source>Height maps folder</source>
        <translation>高度图文件夹</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="56"/>
        <source>Height maps</source>
        <translation>高度图</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="57"/>
        <source>Confidences</source>
        <translation>置信度</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="59"/>
        <source>Height maps (with RPCs)</source>
        <translation>高度图（带 RPC）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="60"/>
        <source>Confidences (same order, optional)</source>
        <translation>置信度（顺序相同，可选）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="62"/>
        <source>DSM resolution (m)</source>
        <translation>DSM 分辨率（米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="63"/>
        <source>Output CRS (optional)</source>
        <translation>输出坐标参考系（可选）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="64"/>
        <source>Aggregation</source>
        <translation>聚合方式</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="65"/>
        <source>Consistent with at least (other views)</source>
        <translation>至少与多少个其他视图一致</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="66"/>
        <source>Minimum confidence (optional; default the matcher&apos;s)</source>
        <translation>最小置信度（可选；默认取匹配方法的阈值）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="67"/>
        <source>Point cloud (LAS)</source>
        <translation>点云（LAS）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="68"/>
        <source>LAS files (*.las)</source>
        <translation>LAS 文件 (*.las)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="69"/>
        <source>TC-SatMVS</source>
        <translation>TC-SatMVS</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="70"/>
        <source>Reconstruct DSM from views</source>
        <translation>由多视影像重建 DSM</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="73"/>
        <source>Fill holes up to (cells; 0 = no interpolation)</source>
        <translation>填补空洞的最大范围（格网数；0 = 不插值）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="72"/>
        <source>Canceled: no DSM was written</source>
        <translation>已取消：未写出 DSM</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="74"/>
        <source>{} points, {:.1f}% of the DSM cells valid, {} at {:.2f} m</source>
        <translation>{} 个点，DSM 有效格网占 {:.1f}%，{}，分辨率 {:.2f} m</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="75"/>
        <source>RPC footprint</source>
        <translation>RPC 覆盖范围</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="76"/>
        <source>Outline of an image on the ground, intersected with the ellipsoid-height surface HEIGHT through the image's RPC camera model.&lt;br&gt;&lt;br&gt;&lt;b&gt;Input image&lt;/b&gt;: a raster with an RPC (GeoTIFF RPC tag, .RPB or _RPC.TXT sidecar, NITF RPC00B).&lt;br&gt;&lt;b&gt;RPC file&lt;/b&gt; (optional): read the RPC from this file instead (.RPB, _RPC.TXT, WHU-TLC .rpc, Pléiades/SPOT DIMAP RPC .XML).&lt;br&gt;&lt;b&gt;Height&lt;/b&gt; (metres above the WGS84 ellipsoid, optional): default HEIGHT_OFF of the RPC.&lt;br&gt;&lt;b&gt;Output&lt;/b&gt;: one polygon in EPSG:4326 along the outer pixel corners, with the file, the height and the viewing angles at the image centre (zenith 0° = nadir; azimuth of the direction towards the satellite, degrees clockwise from north).</source>
        <translation>通过影像的 RPC 相机模型，求影像在地面上与椭球高为 HEIGHT 的曲面相交的轮廓。&lt;br&gt;&lt;br&gt;&lt;b&gt;输入影像&lt;/b&gt;：带 RPC 的栅格（GeoTIFF RPC 标签、.RPB 或 _RPC.TXT 附属文件、NITF RPC00B）。&lt;br&gt;&lt;b&gt;RPC 文件&lt;/b&gt;（可选）：改从此文件读取 RPC（.RPB、_RPC.TXT、WHU-TLC .rpc、Pléiades/SPOT DIMAP RPC .XML）。&lt;br&gt;&lt;b&gt;高度&lt;/b&gt;（WGS84 椭球高，单位米，可选）：默认为 RPC 的 HEIGHT_OFF。&lt;br&gt;&lt;b&gt;输出&lt;/b&gt;：沿像素外角点的一个 EPSG:4326 多边形，带文件名、高度以及影像中心处的观测角（天顶角 0° = 天底；方位角为指向卫星的方向，自北顺时针，单位度）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="77"/>
        <source>Input image with RPC</source>
        <translation>带 RPC 的输入影像</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="78"/>
        <source>RPC file (overrides the image&apos;s RPC)</source>
        <translation>RPC 文件（替代影像自带的 RPC）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="79"/>
        <source>Height above the ellipsoid (m); default HEIGHT_OFF</source>
        <translation>椭球高（米）；默认 HEIGHT_OFF</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="80"/>
        <source>Footprint</source>
        <translation>覆盖范围</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="81"/>
        <source>Height {:.1f} m lies outside the RPC&apos;s validity range [{:.1f}, {:.1f}] m</source>
        <translation>高度 {:.1f} m 超出 RPC 的有效范围 [{:.1f}, {:.1f}] m</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="82"/>
        <source>Layer &apos;{}&apos;: the RPC could not be inverted along the image border at {:.1f} m</source>
        <translation>图层 '{}'：在 {:.1f} m 高度处无法沿影像边界反算 RPC</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="83"/>
        <source>RPC project points</source>
        <translation>RPC 点投影</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="84"/>
        <source>Ground to image (adds col, row, in_image)</source>
        <translation>地面到影像（添加 col、row、in_image）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="85"/>
        <source>Image to ground (adds lon, lat, height)</source>
        <translation>影像到地面（添加 lon、lat、height）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="86"/>
        <source>Pixel centre: (0, 0) is the centre of the top-left pixel (RPC)</source>
        <translation>像素中心：(0, 0) 为左上角像素的中心（RPC）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="87"/>
        <source>Pixel corner: (0, 0) is the top-left corner of the image (GDAL)</source>
        <translation>像素角点：(0, 0) 为影像的左上角（GDAL）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="88"/>
        <source>Projects points through an image&apos;s RPC camera model.&lt;br&gt;&lt;br&gt;&lt;b&gt;Ground to image&lt;/b&gt;: points in any CRS, with a height (metres above the WGS84 ellipsoid) from HEIGHT_FIELD or the constant HEIGHT (default HEIGHT_OFF), get the image coordinates &lt;i&gt;col&lt;/i&gt; (sample, to the right) and &lt;i&gt;row&lt;/i&gt; (line, down) in pixels, and &lt;i&gt;in_image&lt;/i&gt;. Field names that exist in the input get a suffix (col_2).&lt;br&gt;&lt;b&gt;Image to ground&lt;/b&gt;: image coordinates from COL_FIELD / ROW_FIELD (default: the point geometry&apos;s x and y) at the height from HEIGHT_FIELD or HEIGHT are localized to WGS84; the output points are in EPSG:4326 with &lt;i&gt;lon&lt;/i&gt;, &lt;i&gt;lat&lt;/i&gt; (degrees) and &lt;i&gt;height&lt;/i&gt; (m).&lt;br&gt;&lt;b&gt;Pixel convention&lt;/b&gt;: RPC centre convention by default; the corner convention equals the centre convention + 0.5 px on both axes.&lt;br&gt;&lt;b&gt;RPC file&lt;/b&gt; (optional) overrides the image&apos;s own RPC (.RPB, _RPC.TXT, WHU-TLC .rpc, DIMAP .XML).</source>
        <translation>通过影像的 RPC 相机模型投影点。&lt;br&gt;&lt;br&gt;&lt;b&gt;地面到影像&lt;/b&gt;：任意坐标系下的点，高度（WGS84 椭球高，单位米）取自 HEIGHT_FIELD 或常数 HEIGHT（默认 HEIGHT_OFF），得到以像素计的影像坐标 &lt;i&gt;col&lt;/i&gt;（列，向右）和 &lt;i&gt;row&lt;/i&gt;（行，向下）以及 &lt;i&gt;in_image&lt;/i&gt;。与输入中已有字段同名时加后缀（col_2）。&lt;br&gt;&lt;b&gt;影像到地面&lt;/b&gt;：取自 COL_FIELD / ROW_FIELD 的影像坐标（默认为点几何的 x 和 y），在 HEIGHT_FIELD 或 HEIGHT 给定的高度上定位到 WGS84；输出点为 EPSG:4326，带 &lt;i&gt;lon&lt;/i&gt;、&lt;i&gt;lat&lt;/i&gt;（度）和 &lt;i&gt;height&lt;/i&gt;（米）。&lt;br&gt;&lt;b&gt;像素约定&lt;/b&gt;：默认 RPC 像素中心约定；角点约定等于中心约定在两个方向上各加 0.5 像素。&lt;br&gt;&lt;b&gt;RPC 文件&lt;/b&gt;（可选）：替代影像自带的 RPC（.RPB、_RPC.TXT、WHU-TLC .rpc、DIMAP .XML）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="89"/>
        <source>Points</source>
        <translation>点</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="90"/>
        <source>Image with RPC</source>
        <translation>带 RPC 的影像</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="91"/>
        <source>Direction</source>
        <translation>方向</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="92"/>
        <source>Height field (m above the ellipsoid)</source>
        <translation>高度字段（椭球高，米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="93"/>
        <source>Constant height (m); default HEIGHT_OFF</source>
        <translation>常数高度（米）；默认 HEIGHT_OFF</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="94"/>
        <source>Column field (image to ground; default geometry x)</source>
        <translation>列字段（影像到地面；默认为几何 x）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="95"/>
        <source>Row field (image to ground; default geometry y)</source>
        <translation>行字段（影像到地面；默认为几何 y）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="96"/>
        <source>Pixel convention</source>
        <translation>像素约定</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="97"/>
        <source>Projected points</source>
        <translation>投影后的点</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="98"/>
        <source>{} point(s) had no valid image coordinates or height and have no geometry</source>
        <translation>{} 个点没有有效的影像坐标或高度，因而没有几何</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="99"/>
        <source>{}: the input has no field &apos;{}&apos;</source>
        <translation>{}：输入中没有字段 '{}'</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="100"/>
        <source>Field &apos;{}&apos; exists in the input: writing &apos;{}&apos;</source>
        <translation>输入中已有字段 '{}'：改写为 '{}'</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="101"/>
        <source>hills</source>
        <translation>丘陵</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="102"/>
        <source>mountains</source>
        <translation>山地</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="103"/>
        <source>urban</source>
        <translation>城市</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="104"/>
        <source>mixed</source>
        <translation>混合</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="105"/>
        <source>Synthetic multi-view scene</source>
        <translation>合成多视场景</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="106"/>
        <source>Data</source>
        <translation>数据</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="107"/>
        <source>Generates a multi-view satellite scene with exact ground truth: a world on a UTM grid of GSD/2 (fractal terrain with ridges and valleys, water, roads, buildings 5-80 m tall with flat and gabled roofs and courtyards, trees), pushbroom views from a 500 km orbit (forward +22°, nadir, backward −22° as ZY-3, then cross-track views) rendered by ray casting with true occlusion, sun shading and cast shadows, blur and noise, 16-bit; an RPC fitted to each view's physical camera (residuals in scene.json).&lt;br&gt;&lt;br&gt;&lt;b&gt;Seed&lt;/b&gt;: the same seed and parameters give byte-identical files.&lt;br&gt;&lt;b&gt;Width / Height&lt;/b&gt;: size of every view in pixels.&lt;br&gt;&lt;b&gt;Terrain&lt;/b&gt;: hills, mountains, urban or mixed.&lt;br&gt;&lt;b&gt;Views&lt;/b&gt;: number of views (2 or more).&lt;br&gt;&lt;b&gt;GSD&lt;/b&gt;: ground sampling distance at nadir, metres (2.1 m as ZY-3).&lt;br&gt;&lt;b&gt;Output folder&lt;/b&gt; (new or empty): view_i.tif, height_i.tif (height seen by each pixel, image geometry, nodata where no other view sees it), mask_i.tif (0 none, 1 steep, 2 smooth), visibility_i.tif (how many other views see the point), dsm.tif, classes.tif, scene.json, preview.png.</source>
        <translation>生成带精确真值的合成多视卫星场景：GSD/2 的 UTM 格网上的世界（带山脊和山谷的分形地形、水体、道路、5-80 m 高的平顶或双坡顶建筑及庭院、树木），从 500 km 轨道获取的推扫视图（前视 +22°、正视、后视 −22°，同 ZY-3，再加侧视），通过光线投射渲染，含真实遮挡、太阳光照与投射阴影、模糊和噪声，16 位；为每个视图的物理相机拟合 RPC（残差见 scene.json）。&lt;br&gt;&lt;br&gt;&lt;b&gt;随机种子&lt;/b&gt;：相同的种子和参数生成逐字节相同的文件。&lt;br&gt;&lt;b&gt;宽度 / 高度&lt;/b&gt;：每个视图的像素尺寸。&lt;br&gt;&lt;b&gt;地形&lt;/b&gt;：丘陵、山地、城市或混合。&lt;br&gt;&lt;b&gt;视图数&lt;/b&gt;：视图数量（2 个或以上）。&lt;br&gt;&lt;b&gt;GSD&lt;/b&gt;：天底地面采样间隔，单位米（ZY-3 为 2.1 m）。&lt;br&gt;&lt;b&gt;输出文件夹&lt;/b&gt;（新建或为空）：view_i.tif、height_i.tif（每个像素看到的高度，影像几何，无其他视图可见处为无数据）、mask_i.tif（0 无，1 陡峭，2 平缓）、visibility_i.tif（有多少其他视图能看到该点）、dsm.tif、classes.tif、scene.json、preview.png。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="109"/>
        <source>Seed</source>
        <translation>随机种子</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="110"/>
        <source>Width (pixels)</source>
        <translation>宽度（像素）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="111"/>
        <source>Height (pixels)</source>
        <translation>高度（像素）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="112"/>
        <source>Terrain</source>
        <translation>地形</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="113"/>
        <source>Views</source>
        <translation>视图数</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="114"/>
        <source>Ground sampling distance at nadir (m)</source>
        <translation>天底地面采样间隔（米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="115"/>
        <source>Output folder</source>
        <translation>输出文件夹</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="116"/>
        <source>Ground-truth DSM</source>
        <translation>真值 DSM</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="108"/>
        <source>Canceled: no scene was written</source>
        <translation>已取消：未写出场景</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="117"/>
        <source>Synthetic DSM</source>
        <translation>合成 DSM</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="118"/>
        <source>{}: pitch {:+.1f}°, roll {:+.1f}°, RPC fit RMS {:.1e} px, max {:.1e} px</source>
        <translation>{}：俯仰 {:+.1f}°，侧摆 {:+.1f}°，RPC 拟合均方根 {:.1e} 像素，最大 {:.1e} 像素</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="119"/>
        <source>Train TC-SatMVS network</source>
        <translation>训练 TC-SatMVS 网络</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="120"/>
        <source>Network</source>
        <translation>网络</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="122"/>
        <source>Training data (WHU-TLC-format folder)</source>
        <translation>训练数据（WHU-TLC 格式文件夹）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="123"/>
        <source>Epochs</source>
        <translation>轮次</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="124"/>
        <source>Learning rate</source>
        <translation>学习率</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="125"/>
        <source>Iterations per epoch (0 = all samples)</source>
        <translation>每轮迭代次数（0 = 全部样本）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="126"/>
        <source>Crop rows (0 = whole sample)</source>
        <translation>裁剪行数（0 = 整个样本）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="127"/>
        <source>Crop columns (0 = whole sample)</source>
        <translation>裁剪列数（0 = 整个样本）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="128"/>
        <source>Validation samples per epoch (0 = all)</source>
        <translation>每轮验证样本数（0 = 全部）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="129"/>
        <source>Random seed</source>
        <translation>随机种子</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="130"/>
        <source>Device</source>
        <translation>设备</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="136"/>
        <source>Resume from the output folder&apos;s checkpoint</source>
        <translation>从输出文件夹的检查点继续训练</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="137"/>
        <source>Training run folder</source>
        <translation>训练运行文件夹</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="138"/>
        <source>Best weights</source>
        <translation>最佳权重</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="139"/>
        <source>Training log (CSV)</source>
        <translation>训练日志（CSV）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="140"/>
        <source>Give both crop rows and crop columns, or neither</source>
        <translation>请同时给出裁剪行数和列数，或都不给</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="141"/>
        <source>Canceled: the checkpoint of the last finished epoch is kept</source>
        <translation>已取消：保留最后完成轮次的检查点</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="143"/>
        <source>epoch {}: loss {:.3f}, validation MAE {}</source>
        <translation>第 {} 轮：损失 {:.3f}，验证 MAE {}</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="144"/>
        <source>GCCC (classical, no weights)</source>
        <translation>GCCC（经典方法，无需权重）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="145"/>
        <source>TC-SatMVS (network)</source>
        <translation>TC-SatMVS（网络）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="147"/>
        <source>auto</source>
        <translation>自动</translation>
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
        <translation>视图（带 RPC 的栅格）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="151"/>
        <source>Reference view (optional)</source>
        <translation>参考视图（可选）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="152"/>
        <source>Matcher</source>
        <translation>匹配方法</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="153"/>
        <source>Network weights (optional; default the shipped model)</source>
        <translation>网络权重（可选；默认使用随插件提供的模型）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="154"/>
        <source>Minimum height (m)</source>
        <translation>最小高度（米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="155"/>
        <source>Maximum height (m)</source>
        <translation>最大高度（米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="159"/>
        <source>Maximum memory (GB)</source>
        <translation>最大内存（GB）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="160"/>
        <source>At least two views are needed, got {}</source>
        <translation>至少需要两个视图，实际为 {} 个</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="16"/>
        <source>MAE (m)</source>
        <translation>MAE（米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="17"/>
        <source>RMSE (m)</source>
        <translation>RMSE（米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="18"/>
        <source>Share within 2.5 m (0-1)</source>
        <translation>误差小于 2.5 m 的比例（0-1）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="19"/>
        <source>Share within 7.5 m (0-1)</source>
        <translation>误差小于 7.5 m 的比例（0-1）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="20"/>
        <source>Completeness (0-1)</source>
        <translation>完整度（0-1）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="21"/>
        <source>Bias (m)</source>
        <translation>偏差（米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="22"/>
        <source>NMAD (m)</source>
        <translation>NMAD（米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="23"/>
        <source>LE90 (m)</source>
        <translation>LE90（米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="44"/>
        <source>{}, co-registered</source>
        <translation>{}，配准后</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="45"/>
        <source>Shift {} (m)</source>
        <translation>偏移 {}（米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="131"/>
        <source>Start from weights (optional: fine-tuning)</source>
        <translation>初始权重（可选：用于微调）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="54"/>
        <source>Canceled: no height map was written</source>
        <translation>已取消：未写出高度图</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="121"/>
        <source>Trains the TC-SatMVS network (Zhao et al. 2024) on a folder in the WHU-TLC layout (train/ and, for validation, test/ with image/{0,1,2}, rpc/{0,1,2}, height/{0,1,2}; real WHU-TLC or the synthetic exporter's). The paper's recipe: RMSprop, learning rate 1e-3, 25 epochs, halved after epochs 6, 8 and 12, batch 1, loss 0.5 L1 + 2 L2 (Eq. 10–11). Every epoch is validated (MAE, RMSE, &amp;lt; 2.5 m, &amp;lt; 7.5 m of the height maps) and logged to log.csv, log.json and curves.png in the output folder; best.pt and last.pt are weights for the MODEL parameter of 'Reconstruct DSM from views'; checkpoint.pt lets a run resume. &lt;br&gt;&lt;br&gt;&lt;b&gt;Iterations per epoch&lt;/b&gt;: 0 = the whole train split. &lt;b&gt;Crop rows / cols&lt;/b&gt;: a random reference window per sample (0 = the whole 384 x 768 sample; 128 x 256 makes CPU training practical). &lt;b&gt;Validation samples&lt;/b&gt;: 0 = the whole test split. &lt;b&gt;Start from weights&lt;/b&gt;: fine-tune a .pt file (the shipped model, or your own) instead of starting from random weights. Canceling stops after the current iteration and keeps the last epoch's checkpoint. &lt;br&gt;&lt;br&gt;&lt;b&gt;Real views (optional)&lt;/b&gt;: two or more images of one scene of your own, with RPCs and no reference DSM, and their &lt;b&gt;height range&lt;/b&gt; (required with them): every iteration then adds a window of them with a photometric loss (each source warped onto the reference at the predicted heights must look like it: SSIM and L1, both stages, edge-aware smoothness), weighted by &lt;b&gt;Real-view loss weight&lt;/b&gt;, beside the labelled sample. This adapts the network to real imagery; validation still uses the labelled test split, and log.csv gains train_selfsup and val_photometric. Needs PyTorch; a CUDA GPU is used when present (DEVICE auto).</source>
        <translation>在 WHU-TLC 格式的文件夹上训练 TC-SatMVS 网络（Zhao 等 2024）（train/ 以及用于验证的 test/，包含 image/{0,1,2}、rpc/{0,1,2}、height/{0,1,2}；可为真实 WHU-TLC 或合成导出器的数据）。采用论文的方案：RMSprop，学习率 1e-3，25 个轮次，在第 6、8、12 轮后减半，批大小 1，损失 0.5 L1 + 2 L2（式 10–11）。每轮都进行验证（高度图的 MAE、RMSE、&amp;lt; 2.5 m、&amp;lt; 7.5 m），并记录到输出文件夹中的 log.csv、log.json 和 curves.png；best.pt 和 last.pt 是可用于“由多视影像重建 DSM”的 MODEL 参数的权重；checkpoint.pt 用于断点续训。&lt;br&gt;&lt;br&gt;&lt;b&gt;每轮迭代次数&lt;/b&gt;：0 = 整个训练集。&lt;b&gt;裁剪行数 / 列数&lt;/b&gt;：每个样本随机取一个参考窗口（0 = 整个 384 x 768 样本；128 x 256 可使 CPU 训练切实可行）。&lt;b&gt;验证样本数&lt;/b&gt;：0 = 整个测试集。&lt;b&gt;初始权重&lt;/b&gt;：在某个 .pt 文件（随插件提供的模型或您自己的模型）基础上微调，而不是从随机权重开始。取消后在当前迭代结束时停止，并保留最后完成轮次的检查点。&lt;br&gt;&lt;br&gt;&lt;b&gt;真实影像（可选）&lt;/b&gt;：您自己的同一场景的两幅或更多影像，带 RPC、无参考 DSM，以及它们的&lt;b&gt;高程范围&lt;/b&gt;（使用真实影像时必填）：此后每次迭代都会在带标签样本之外加入这些影像的一个窗口，并施加光度损失（每幅源影像按预测高程经 RPC 投影到参考影像上后应与之相似：SSIM 与 L1，两个阶段，边缘感知平滑），权重为&lt;b&gt;真实影像损失权重&lt;/b&gt;。这使网络适应真实影像；验证仍使用带标签的测试集，log.csv 中增加 train_selfsup 和 val_photometric 两列。需要 PyTorch；若有 CUDA GPU 则使用（DEVICE 为 auto）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="132"/>
        <source>Real views of one scene, unlabelled (optional: self-supervised)</source>
        <translation>同一场景的真实影像，无真值（可选：自监督）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="133"/>
        <source>Real views: minimum height (m)</source>
        <translation>真实影像：最小高程（m）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="134"/>
        <source>Real views: maximum height (m)</source>
        <translation>真实影像：最大高程（m）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="135"/>
        <source>Real-view loss weight</source>
        <translation>真实影像损失权重</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="142"/>
        <source>Real views need their height range: give both the minimum and the maximum height</source>
        <translation>真实影像需要其高程范围：请同时给出最小和最大高程</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="146"/>
        <source>Automatic (the better matcher for the views&apos; ground sampling distance)</source>
        <translation>自动（按视图地面采样距离选择更好的匹配方法）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="156"/>
        <source>Adapt the network to these views first (iterations; 0 = no)</source>
        <translation>先使网络适应这些视图（迭代次数；0 = 否）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="157"/>
        <source>Adapted network weights</source>
        <translation>适应后的网络权重</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="158"/>
        <source>Network weights (*.pt)</source>
        <translation>网络权重 (*.pt)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="51"/>
        <source>The first half of 'Reconstruct DSM from views': every view serves as reference in turn and gets a height map (metres above the ellipsoid, image geometry, the view's RPC attached) and a confidence raster (TC-SatMVS: probability mass near the estimate, 0 to 1; GCCC: best SNCC, −1 to 1), and with TC-SatMVS a σ raster (the spread of the height probabilities, metres, Eq. 8). Inspect or edit them, then run 'Fuse height maps' (its minimum confidence defaults to the matcher's, read from heightmaps.json). Parameters as in 'Reconstruct DSM from views'. Needs PyTorch.</source>
        <translation>“由多视影像重建 DSM”的前半部分：每个视图依次作为参考，得到一幅高度图（椭球高，单位米，影像几何，附带该视图的 RPC）和一幅置信度栅格（TC-SatMVS：估计值附近的概率质量，0 到 1；GCCC：最佳 SNCC，−1 到 1），使用 TC-SatMVS 时还有一幅 σ 栅格（高度概率的离散程度，单位米，式 8）。可先检查或编辑它们，再运行“融合高度图”（其最小置信度默认取匹配方法的阈值，从 heightmaps.json 读取）。参数同“由多视影像重建 DSM”。需要 PyTorch。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="53"/>
        <source>The second half of 'Reconstruct DSM from views': height maps in image geometry (each with its view's RPC, as 'Estimate height maps' writes them) are checked for geometric consistency (reprojection &amp;lt; 1 px, height difference &amp;lt; 2 m, with MIN_VIEWS other maps), turned into points and rasterized (maximum per cell by default, as Zhao et al. 2024; median or mean). Confidence rasters are optional (pixels below MIN_CONFIDENCE are dropped; default the matcher's threshold recorded in heightmaps.json beside the maps, else 0.5). With TC-SatMVS's σ rasters (SIGMAS, optional) the filter is uncertainty-aware, as in 'Reconstruct DSM from views': a pixel no other map agrees with is kept at its own height when its σ is at most 4 GSD and no other map's height lies beyond max(2 m, 1.5 σ) of it.</source>
        <translation>“由多视影像重建 DSM”的后半部分：影像几何下的高度图（各自带有其视图的 RPC，即“估计高度图”写出的格式）经几何一致性检验（重投影 &amp;lt; 1 像素、高差 &amp;lt; 2 m，且与 MIN_VIEWS 幅其他高度图一致）后转为点并栅格化（默认每格取最大值，同 Zhao 等 2024；也可取中值或均值）。置信度栅格可选（低于 MIN_CONFIDENCE 的像素被剔除；默认取 heightmaps.json 中记录的匹配方法阈值，否则为 0.5）。给出 TC-SatMVS 的 σ 栅格（SIGMAS，可选）时，一致性检验顾及不确定性，与“由多视影像重建 DSM”相同：没有其他高度图与之一致的像素，若其 σ 不超过 4 倍 GSD，且没有任何其他高度图的高度与之相差超过 max(2 m, 1.5 σ)，则以其自身高度保留。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="58"/>
        <source>Height σ (TC-SatMVS)</source>
        <translation>高度 σ（TC-SatMVS）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="61"/>
        <source>Height σ rasters (same order, optional)</source>
        <translation>高度 σ 栅格（顺序相同，可选）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="71"/>
        <source>Turns two or more satellite images with RPC camera models into a DSM. Every view serves as reference in turn and gets a height map, tile by tile (384 x 768 pixels, 5% overlap), from one of two matchers (by default the one the benchmarks found better for the views' ground sampling distance: TC-SatMVS from 1 m, GCCC below; see the README). &lt;b&gt;TC-SatMVS&lt;/b&gt; (Zhao et al. 2024): a two-stage network — features with contextual attention, RPC warping of the source features onto 32 height planes over the whole range at 1/4 resolution, a variance cost volume (Eq. 6), recurrent GRU regularization, softmax and expectation (Eq. 7), then 16 planes per pixel (the paper's 8 in training) within ±1.5 σ of that estimate (Eq. 8–9) at full resolution; its confidence is the probability mass near the estimate. &lt;b&gt;GCCC&lt;/b&gt; (after SAT-PP, no weights): for every pixel and height hypothesis, projection into all other views through the RPCs, NCC averaged over views in windows spanning about 4.5 m on the ground (5 x 5 pixels at 2.1 m GSD, 9 x 9 at 0.5 m), coarse to fine over 3 pyramid levels, parabolic refinement. A median of the height maps over about 2.5 m of ground (none at 2.1 m, 5 x 5 at 0.5 m) removes pixel noise; heights consistent between views (reprojection &amp;lt; 1 px, height difference &amp;lt; 2 m; with TC-SatMVS also a pixel no other view agrees with whose height σ is at most 4 GSD and that no other view's height contradicts beyond max(2 m, 1.5 σ), at its own height) become points in the output CRS, rasterized with the maximum per cell as the paper does (section 2.5); cells without points are nodata.&lt;br&gt;&lt;br&gt;&lt;b&gt;Views&lt;/b&gt;: rasters with RPCs (repeat INPUTS on the command line). &lt;b&gt;Reference&lt;/b&gt;: default the most nadir view. &lt;b&gt;Matcher&lt;/b&gt;: 0 GCCC, 1 TC-SatMVS, 2 automatic (the default: TC-SatMVS when the reference view's GSD is at least the one the shipped weights' card names, 1 m, or 0.45 m when the network is adapted to the views (below), and PyTorch and the weights are there; else GCCC). &lt;b&gt;Network weights&lt;/b&gt;: a .pt file from 'Train TC-SatMVS network' (default: the shipped model, trained on synthetic scenes). &lt;b&gt;Device&lt;/b&gt;: auto (CUDA when PyTorch sees a GPU), cpu, cuda. &lt;b&gt;Height min / max&lt;/b&gt; (m, ellipsoidal): default HEIGHT_OFF ± HEIGHT_SCALE intersected over views. &lt;b&gt;Resolution&lt;/b&gt; (m): default 2.5 x the reference's GSD. &lt;b&gt;CRS&lt;/b&gt;: default the UTM zone of the scene centre. &lt;b&gt;Max memory&lt;/b&gt; (GB, default 4) bounds the tile size. &lt;b&gt;Fill holes&lt;/b&gt; (cells, default 0 = no interpolation). &lt;b&gt;Adapt the network&lt;/b&gt; (iterations, default 0 = no; TC-SatMVS only): before matching, fine-tune the network on random windows of these views, self-supervised (each source warped onto the reference at the predicted heights must look like it; no reference heights needed); 300 iterations take about 8 minutes on a 2-core CPU (100 about 3) and made the height maps more complete and more consistent across views on real and synthetic scenes (see the README; at 2 m GSD 100 did as well as 300); the adapted weights can be saved and given as &lt;b&gt;Network weights&lt;/b&gt; for more of the same scene. Optional outputs: a LAS point cloud and a folder of per-view height, confidence and fused rasters (image geometry, RPC attached); a JSON summary is written beside the DSM. Both matchers need PyTorch.</source>
        <translation>将两幅或更多带 RPC 相机模型的卫星影像转换为 DSM。每个视图依次作为参考，按瓦片（384 x 768 像素，5% 重叠）由两种匹配方法之一得到高度图（默认采用基准测试中对该视图地面采样距离表现更好的方法：1 m 及以上为 TC-SatMVS，以下为 GCCC；见 README）。&lt;b&gt;TC-SatMVS&lt;/b&gt;（Zhao 等 2024）：两阶段网络——带上下文注意力的特征提取；在 1/4 分辨率下将源视图特征经 RPC 变换到覆盖整个高程范围的 32 个高度平面；方差代价体（式 6）；循环 GRU 正则化；softmax 与期望（式 7）；然后在全分辨率下于该估计值 ±1.5 σ 内每像素取 16 个平面（训练时按论文取 8 个）（式 8–9）；其置信度为估计值附近的概率质量。&lt;b&gt;GCCC&lt;/b&gt;（参照 SAT-PP，无需权重）：对每个像素和每个高度假设，通过 RPC 投影到所有其他视图，在地面约 4.5 m 范围的窗口内计算 NCC 并在视图间取平均（GSD 2.1 m 时为 5 x 5 像素，0.5 m 时为 9 x 9），在 3 层金字塔上由粗到精，抛物线精化。对高度图做地面约 2.5 m 范围的中值滤波（2.1 m 时不滤波，0.5 m 时为 5 x 5）以去除像素级噪声；视图间一致的高度（重投影 &amp;lt; 1 像素，高差 &amp;lt; 2 m；使用 TC-SatMVS 时，没有其他视图与之一致、高度 σ 不超过 4 倍 GSD 且没有其他视图的高度与之相差超过 max(2 m, 1.5 σ) 的像素也以其自身高度保留）转为输出坐标系中的点，按论文（第 2.5 节）每格取最大值栅格化；无点的格网为无数据。&lt;br&gt;&lt;br&gt;&lt;b&gt;视图&lt;/b&gt;：带 RPC 的栅格（命令行中重复 INPUTS）。&lt;b&gt;参考视图&lt;/b&gt;：默认最接近天底的视图。&lt;b&gt;匹配方法&lt;/b&gt;：0 GCCC，1 TC-SatMVS，2 自动（默认：参考视图的 GSD 不小于随附权重说明卡给出的值（1 m；网络先适配这些视图时为 0.45 m，见下文）且 PyTorch 与权重均可用时用 TC-SatMVS，否则用 GCCC）。&lt;b&gt;网络权重&lt;/b&gt;：由“训练 TC-SatMVS 网络”得到的 .pt 文件（默认：随插件提供、在合成场景上训练的模型）。&lt;b&gt;设备&lt;/b&gt;：auto（PyTorch 检测到 GPU 时用 CUDA）、cpu、cuda。&lt;b&gt;最小 / 最大高度&lt;/b&gt;（米，椭球高）：默认 HEIGHT_OFF ± HEIGHT_SCALE 在各视图间的交集。&lt;b&gt;分辨率&lt;/b&gt;（米）：默认为参考视图 GSD 的 2.5 倍。&lt;b&gt;坐标参考系&lt;/b&gt;：默认场景中心所在的 UTM 带。&lt;b&gt;最大内存&lt;/b&gt;（GB，默认 4）限制瓦片大小。&lt;b&gt;填补空洞&lt;/b&gt;（格网数，默认 0 = 不插值）。&lt;b&gt;使网络适应这些视图&lt;/b&gt;（迭代次数，默认 0 = 不适应；仅 TC-SatMVS）：匹配前，以自监督方式在这些视图的随机窗口上微调网络（每个源影像按预测高度经 RPC 投影到参考影像上后应与参考影像一致；无需参考高度）；在 2 核 CPU 上 300 次迭代约需 8 分钟（100 次约 3 分钟），在真实和合成场景上使高度图更完整、视图间更一致（见 README；在 2 米 GSD 下 100 次与 300 次效果相当）；适应后的权重可以保存，并作为&lt;b&gt;网络权重&lt;/b&gt;用于同一场景的其他部分。可选输出：LAS 点云，以及每个视图的高度、置信度和融合结果栅格文件夹（影像几何，附带 RPC）；DSM 旁会写出 JSON 摘要。两种匹配方法都需要 PyTorch。</translation>
    </message>
</context>
</TS>
