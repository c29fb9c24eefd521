<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>TCSatMVS</name>
    <message>
        <location filename="../build/i18n/strings.py" line="24"/>
        <source>RPC geometry</source>
        <translation>RPC 几何</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="29"/>
        <source>This algorithm needs PyTorch, which the Python of this QGIS ({}) cannot import. Install it with: {} (or run &apos;make setup&apos; in the plugin&apos;s checkout; see the README, &apos;Installing PyTorch&apos;).</source>
        <translation>此算法需要 PyTorch，但本 QGIS 的 Python（{}）无法导入它。请用以下命令安装：{}（或在插件源码目录中运行 'make setup'；参见 README 的 'Installing PyTorch' 一节）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="30"/>
        <source>No raster layer given for {}</source>
        <translation>未为 {} 提供栅格图层</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="32"/>
        <source>Layer &apos;{}&apos;: {}</source>
        <translation>图层 '{}'：{}</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="33"/>
        <source>DSM grid (resample the reference)</source>
        <translation>DSM 格网（重采样参考数据）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="34"/>
        <source>Reference grid (resample the DSM)</source>
        <translation>参考格网（重采样 DSM）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="35"/>
        <source>Ellipsoidal heights</source>
        <translation>椭球高</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="36"/>
        <source>EGM96 geoid heights</source>
        <translation>EGM96 大地水准面高</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="37"/>
        <source>EGM2008 geoid heights</source>
        <translation>EGM2008 大地水准面高</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="39"/>
        <source>Bilinear</source>
        <translation>双线性</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="40"/>
        <source>Average</source>
        <translation>平均值</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="41"/>
        <source>Maximum (matches a max-aggregated DSM)</source>
        <translation>最大值（与按最大值聚合的 DSM 一致）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="42"/>
        <source>Median</source>
        <translation>中值</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="51"/>
        <source>DSM accuracy report</source>
        <translation>DSM 精度报告</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="52"/>
        <source>Accuracy</source>
        <translation>精度</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="68"/>
        <source>DSM to evaluate</source>
        <translation>待评价的 DSM</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="69"/>
        <source>Reference DSM</source>
        <translation>参考 DSM</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="72"/>
        <source>Region minimum value</source>
        <translation>区域最小值</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="73"/>
        <source>Co-register (Nuth &amp; Kääb)</source>
        <translation>配准（Nuth &amp; Kääb）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="74"/>
        <source>Evaluation grid</source>
        <translation>评价格网</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="75"/>
        <source>Reference resampling onto the DSM grid</source>
        <translation>参考数据重采样到 DSM 格网的方法</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="76"/>
        <source>DSM heights</source>
        <translation>DSM 高程</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="77"/>
        <source>Reference heights</source>
        <translation>参考高程</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="79"/>
        <source>HTML report</source>
        <translation>HTML 报告</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="80"/>
        <source>HTML files (*.html)</source>
        <translation>HTML 文件 (*.html)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="81"/>
        <source>JSON figures</source>
        <translation>JSON 指标</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="82"/>
        <source>JSON files (*.json)</source>
        <translation>JSON 文件 (*.json)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="83"/>
        <source>Difference raster (DSM − reference)</source>
        <translation>差值栅格（DSM − 参考）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="84"/>
        <source>Both a DSM and a reference raster are needed</source>
        <translation>需要同时提供 DSM 和参考栅格</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="85"/>
        <source>MAE {:.3f} m, RMSE {:.3f} m, completeness {:.1f}%</source>
        <translation>MAE {:.3f} m，RMSE {:.3f} m，完整度 {:.1f}%</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="355"/>
        <source>max</source>
        <translation>最大值</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="356"/>
        <source>median</source>
        <translation>中值</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="357"/>
        <source>mean</source>
        <translation>均值</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="88"/>
        <source>Estimate height maps</source>
        <translation>估计高度图</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="89"/>
        <source>DSM</source>
        <translation>DSM</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="99"/>
        <source>Fuse height maps</source>
        <translation>融合高度图</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="95"/>
        <source>Height maps folder</source>
        <translation>高度图文件夹</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="96"/>
        <source>Height maps</source>
        <translation>高度图</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="97"/>
        <source>Confidences</source>
        <translation>置信度</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="106"/>
        <source>Height maps (with RPCs)</source>
        <translation>高度图（带 RPC）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="332"/>
        <source>DSM resolution (m)</source>
        <translation>DSM 分辨率（米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="109"/>
        <source>Aggregation</source>
        <translation>聚合方式</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="110"/>
        <source>Consistent with at least (other views)</source>
        <translation>至少与多少个其他视图一致</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="155"/>
        <source>TC-SatMVS</source>
        <translation>TC-SatMVS</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="156"/>
        <source>Reconstruct DSM from views</source>
        <translation>由多视影像重建 DSM</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="161"/>
        <source>Fill holes up to (cells; 0 = no interpolation)</source>
        <translation>填补空洞的最大范围（格网数；0 = 不插值）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="105"/>
        <source>Canceled: no DSM was written</source>
        <translation>已取消：未写出 DSM</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="162"/>
        <source>{} points, {:.1f}% of the DSM cells valid, {} at {:.2f} m</source>
        <translation>{} 个点，DSM 有效格网占 {:.1f}%，{}，分辨率 {:.2f} m</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="163"/>
        <source>RPC footprint</source>
        <translation>RPC 覆盖范围</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="168"/>
        <source>Input image with RPC</source>
        <translation>带 RPC 的输入影像</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="27"/>
        <source>RPC file (overrides the image&apos;s RPC)</source>
        <translation>RPC 文件（替代影像自带的 RPC）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="169"/>
        <source>Height above the ellipsoid (m); default HEIGHT_OFF</source>
        <translation>椭球高（米）；默认 HEIGHT_OFF</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="170"/>
        <source>Footprint</source>
        <translation>覆盖范围</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="171"/>
        <source>Height {:.1f} m lies outside the RPC&apos;s validity range [{:.1f}, {:.1f}] m</source>
        <translation>高度 {:.1f} m 超出 RPC 的有效范围 [{:.1f}, {:.1f}] m</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="172"/>
        <source>Layer &apos;{}&apos;: the RPC could not be inverted along the image border at {:.1f} m</source>
        <translation>图层 '{}'：在 {:.1f} m 高度处无法沿影像边界反算 RPC</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="173"/>
        <source>RPC project points</source>
        <translation>RPC 点投影</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="174"/>
        <source>Ground to image (adds col, row, in_image)</source>
        <translation>地面到影像（添加 col、row、in_image）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="175"/>
        <source>Image to ground (adds lon, lat, height)</source>
        <translation>影像到地面（添加 lon、lat、height）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="22"/>
        <source>Pixel centre: (0, 0) is the centre of the top-left pixel (RPC)</source>
        <translation>像素中心：(0, 0) 为左上角像素的中心（RPC）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="23"/>
        <source>Pixel corner: (0, 0) is the top-left corner of the image (GDAL)</source>
        <translation>像素角点：(0, 0) 为影像的左上角（GDAL）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="184"/>
        <source>Points</source>
        <translation>点</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="125"/>
        <source>Image with RPC</source>
        <translation>带 RPC 的影像</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="185"/>
        <source>Direction</source>
        <translation>方向</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="186"/>
        <source>Height field (m above the ellipsoid)</source>
        <translation>高度字段（椭球高，米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="187"/>
        <source>Constant height (m); default HEIGHT_OFF</source>
        <translation>常数高度（米）；默认 HEIGHT_OFF</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="188"/>
        <source>Column field (image to ground; default geometry x)</source>
        <translation>列字段（影像到地面；默认为几何 x）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="189"/>
        <source>Row field (image to ground; default geometry y)</source>
        <translation>行字段（影像到地面；默认为几何 y）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="28"/>
        <source>Pixel convention</source>
        <translation>像素约定</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="190"/>
        <source>Projected points</source>
        <translation>投影后的点</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="191"/>
        <source>{} point(s) had no valid image coordinates or height and have no geometry</source>
        <translation>{} 个点没有有效的影像坐标或高度，因而没有几何</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="130"/>
        <source>{}: the input has no field &apos;{}&apos;</source>
        <translation>{}：输入中没有字段 '{}'</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="192"/>
        <source>Field &apos;{}&apos; exists in the input: writing &apos;{}&apos;</source>
        <translation>输入中已有字段 '{}'：改写为 '{}'</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="193"/>
        <source>hills</source>
        <translation>丘陵</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="194"/>
        <source>mountains</source>
        <translation>山地</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="195"/>
        <source>urban</source>
        <translation>城市</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="196"/>
        <source>mixed</source>
        <translation>混合</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="199"/>
        <source>Synthetic multi-view scene</source>
        <translation>合成多视场景</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="200"/>
        <source>Data</source>
        <translation>数据</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="212"/>
        <source>Seed</source>
        <translation>随机种子</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="213"/>
        <source>Width (pixels)</source>
        <translation>宽度（像素）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="214"/>
        <source>Height (pixels)</source>
        <translation>高度（像素）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="215"/>
        <source>Terrain</source>
        <translation>地形</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="216"/>
        <source>Views</source>
        <translation>视图数</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="217"/>
        <source>Ground sampling distance at nadir (m)</source>
        <translation>天底地面采样间隔（米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="13"/>
        <source>Output folder</source>
        <translation>输出文件夹</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="220"/>
        <source>Ground-truth DSM</source>
        <translation>真值 DSM</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="211"/>
        <source>Canceled: no scene was written</source>
        <translation>已取消：未写出场景</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="222"/>
        <source>Synthetic DSM</source>
        <translation>合成 DSM</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="223"/>
        <source>{}: pitch {:+.1f}°, roll {:+.1f}°, RPC fit RMS {:.1e} px, max {:.1e} px</source>
        <translation>{}：俯仰 {:+.1f}°，侧摆 {:+.1f}°，RPC 拟合均方根 {:.1e} 像素，最大 {:.1e} 像素</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="225"/>
        <source>Train TC-SatMVS network</source>
        <translation>训练 TC-SatMVS 网络</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="226"/>
        <source>Network</source>
        <translation>网络</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="244"/>
        <source>Training data (WHU-TLC-format folder)</source>
        <translation>训练数据（WHU-TLC 格式文件夹）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="245"/>
        <source>Epochs</source>
        <translation>轮次</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="246"/>
        <source>Learning rate</source>
        <translation>学习率</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="247"/>
        <source>Iterations per epoch (0 = all samples)</source>
        <translation>每轮迭代次数（0 = 全部样本）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="248"/>
        <source>Crop rows (0 = whole sample)</source>
        <translation>裁剪行数（0 = 整个样本）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="249"/>
        <source>Crop columns (0 = whole sample)</source>
        <translation>裁剪列数（0 = 整个样本）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="250"/>
        <source>Validation samples per epoch (0 = all)</source>
        <translation>每轮验证样本数（0 = 全部）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="251"/>
        <source>Random seed</source>
        <translation>随机种子</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="252"/>
        <source>Device</source>
        <translation>设备</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="258"/>
        <source>Resume from the output folder&apos;s checkpoint</source>
        <translation>从输出文件夹的检查点继续训练</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="259"/>
        <source>Training run folder</source>
        <translation>训练运行文件夹</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="260"/>
        <source>Best weights</source>
        <translation>最佳权重</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="261"/>
        <source>Training log (CSV)</source>
        <translation>训练日志（CSV）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="262"/>
        <source>Give both crop rows and crop columns, or neither</source>
        <translation>请同时给出裁剪行数和列数，或都不给</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="263"/>
        <source>Canceled: the checkpoint of the last finished epoch is kept</source>
        <translation>已取消：保留最后完成轮次的检查点</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="265"/>
        <source>epoch {}: loss {:.3f}, validation MAE {}</source>
        <translation>第 {} 轮：损失 {:.3f}，验证 MAE {}</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="266"/>
        <source>GCCC (classical, no weights)</source>
        <translation>GCCC（经典方法，无需权重）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="267"/>
        <source>TC-SatMVS (network)</source>
        <translation>TC-SatMVS（网络）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="270"/>
        <source>auto</source>
        <translation>自动</translation>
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
        <translation>视图（带 RPC 的栅格）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="320"/>
        <source>Matcher</source>
        <translation>匹配方法</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="322"/>
        <source>Minimum height (m)</source>
        <translation>最小高度（米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="323"/>
        <source>Maximum height (m)</source>
        <translation>最大高度（米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="78"/>
        <source>Maximum memory (GB)</source>
        <translation>最大内存（GB）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="346"/>
        <source>At least two views are needed, got {}</source>
        <translation>至少需要两个视图，实际为 {} 个</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="43"/>
        <source>MAE (m)</source>
        <translation>MAE（米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="44"/>
        <source>RMSE (m)</source>
        <translation>RMSE（米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="45"/>
        <source>Share within 2.5 m (0-1)</source>
        <translation>误差小于 2.5 m 的比例（0-1）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="46"/>
        <source>Share within 7.5 m (0-1)</source>
        <translation>误差小于 7.5 m 的比例（0-1）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="47"/>
        <source>Completeness (0-1)</source>
        <translation>完整度（0-1）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="48"/>
        <source>Bias (m)</source>
        <translation>偏差（米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="49"/>
        <source>NMAD (m)</source>
        <translation>NMAD（米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="50"/>
        <source>LE90 (m)</source>
        <translation>LE90（米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="86"/>
        <source>{}, co-registered</source>
        <translation>{}，配准后</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="87"/>
        <source>Shift {} (m)</source>
        <translation>偏移 {}（米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="94"/>
        <source>Canceled: no height map was written</source>
        <translation>已取消：未写出高度图</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="255"/>
        <source>Real views: minimum height (m)</source>
        <translation>真实影像：最小高程（m）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="256"/>
        <source>Real views: maximum height (m)</source>
        <translation>真实影像：最大高程（m）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="257"/>
        <source>Real-view loss weight</source>
        <translation>真实影像损失权重</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="264"/>
        <source>Real views need their height range: give both the minimum and the maximum height</source>
        <translation>真实影像需要其高程范围：请同时给出最小和最大高程</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="268"/>
        <source>Automatic (the better matcher for the views&apos; ground sampling distance)</source>
        <translation>自动（按视图地面采样距离选择更好的匹配方法）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="327"/>
        <source>Adapt the network to these views first (iterations; 0 = no)</source>
        <translation>先使网络适应这些视图（迭代次数；0 = 否）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="328"/>
        <source>Adapted network weights</source>
        <translation>适应后的网络权重</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="329"/>
        <source>Network weights (*.pt)</source>
        <translation>网络权重 (*.pt)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="98"/>
        <source>Height σ (TC-SatMVS)</source>
        <translation>高度 σ（TC-SatMVS）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="53"/>
        <source>Compares a DSM with a reference surface (LiDAR, a national DEM, another pipeline's DSM) on the cells valid in both; differences are DSM minus reference, in metres. Figures: MAE, RMSE, shares within 2.5 and 7.5 m, completeness (as Zhao et al. 2024), bias, median, NMAD, LE90, per class and per slope. By default the DSM is first co-registered to the reference (Nuth &amp; Kääb 2011); the shift is reported and the raw figures are kept. &lt;b&gt;Outputs&lt;/b&gt;: an HTML report with plots, a JSON file, an optional difference raster, and the main figures as outputs for models. Heights are ellipsoidal unless flagged EGM96 or EGM2008.</source>
        <translation>在两者均有效的格网上将 DSM 与参考表面（LiDAR、国家级 DEM、其他流程的 DSM）比较；差值为 DSM 减参考，单位米。指标：MAE、RMSE、2.5 m 与 7.5 m 以内比例、完整度（同 Zhao 等 2024）、偏差、中位数、NMAD、LE90，并按类别和坡度统计。默认先将 DSM 与参考配准（Nuth &amp; Kääb 2011），报告平移量并保留原始指标。&lt;b&gt;输出&lt;/b&gt;：带图表的 HTML 报告、JSON 文件、可选的差值栅格，以及供模型使用的主要指标输出。高程默认为椭球高，除非标记为 EGM96 或 EGM2008。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="55"/>
        <source>The DSM to judge, in any CRS and cell size.</source>
        <translation>待评价的 DSM，可为任意坐标系和格网尺寸。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="56"/>
        <source>The surface taken as true, in any CRS and cell size.</source>
        <translation>作为真值的表面，可为任意坐标系和格网尺寸。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="57"/>
        <source>Integer classes (&gt; 0) reported separately: a land-cover raster, or a synthetic scene&apos;s classes.tif.</source>
        <translation>分别报告的整数类别（&gt; 0）：土地覆盖栅格，或合成场景的 classes.tif。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="58"/>
        <source>Evaluate only where this raster is at least the region minimum: an area of interest, or a synthetic scene&apos;s coverage.tif (3 = seen by all three views).</source>
        <translation>只在此栅格不小于区域最小值处评价：感兴趣区，或合成场景的 coverage.tif（3 = 三个视角均可见）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="59"/>
        <source>Cells of the region raster below this value are left out.</source>
        <translation>区域栅格中小于此值的格网被排除。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="60"/>
        <source>Shift the DSM onto the reference (Nuth &amp; Kääb 2011) before the co-registered figures; the raw figures are always reported.</source>
        <translation>计算配准后指标前先将 DSM 平移到参考上（Nuth &amp; Kääb 2011）；原始指标始终报告。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="61"/>
        <source>Resample the reference onto the DSM&apos;s grid (the default) or the DSM onto the reference&apos;s.</source>
        <translation>将参考重采样到 DSM 的格网（默认），或将 DSM 重采样到参考的格网。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="62"/>
        <source>Bilinear for a reference of a similar cell size; average, maximum or median for a much finer one (maximum matches a DSM rasterized with the maximum per cell).</source>
        <translation>格网尺寸相近的参考用双线性；细得多的参考用均值、最大值或中位数（最大值与按格网取最大值栅格化的 DSM 相对应）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="64"/>
        <source>A self-contained page: the figures raw and co-registered, per class and slope, a difference map, a histogram, hillshades and the error against slope.</source>
        <translation>独立的网页：原始与配准后的指标、按类别和坡度的统计、差值图、直方图、晕渲图以及误差随坡度的变化。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="65"/>
        <source>Every figure under stable keys (shares as fractions 0–1; null where nothing was compared).</source>
        <translation>每项指标使用固定的键名（比例为 0–1 的小数；无可比较数据时为 null）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="66"/>
        <source>DSM minus reference on the evaluation grid (float32, nodata −9999).</source>
        <translation>评价格网上的 DSM 减参考（float32，nodata −9999）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="90"/>
        <source>The first half of 'Reconstruct DSM from views': every view serves as reference in turn and gets a height map (metres above the ellipsoid, image geometry, the view's RPC attached) and a confidence raster, and with TC-SatMVS a σ raster (the spread of its height estimate, metres). Inspect or edit them, then run 'Fuse height maps'; the folder's heightmaps.json records the matcher and its confidence threshold, which 'Fuse height maps' reads. Parameters as in 'Reconstruct DSM from views'. Needs PyTorch.</source>
        <translation>“由多视影像重建 DSM”的前半部分：每个视角轮流作为参考影像，得到一幅高度图（椭球高，单位米，影像几何，附带该视角的 RPC）和一幅置信度栅格，使用 TC-SatMVS 时还得到 σ 栅格（其高度估计的离散程度，单位米）。可查看或编辑它们，然后运行“融合高度图”；文件夹中的 heightmaps.json 记录匹配方法及其置信度阈值，“融合高度图”会读取它。参数同“由多视影像重建 DSM”。需要 PyTorch。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="93"/>
        <source>A folder for each view's height, confidence and σ rasters and heightmaps.json.</source>
        <translation>存放各视角高度、置信度和 σ 栅格以及 heightmaps.json 的文件夹。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="101"/>
        <source>Each view&apos;s height raster in image geometry, carrying its view&apos;s RPC.</source>
        <translation>各视角影像几何下的高度栅格，附带该视角的 RPC。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="102"/>
        <source>The matcher&apos;s confidence rasters in the order of the height maps; without them every pixel has confidence 1.</source>
        <translation>与高度图顺序相同的匹配置信度栅格；不提供时每个像素的置信度为 1。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="103"/>
        <source>TC-SatMVS's σ rasters in the order of the height maps; default those heightmaps.json lists for these very maps.</source>
        <translation>与高度图顺序相同的 TC-SatMVS σ 栅格；默认使用 heightmaps.json 为这些高度图列出的栅格。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="112"/>
        <source>How many other views a pixel&apos;s height must agree with (round trip within {} px, heights within {} m).</source>
        <translation>像素高度须与多少个其他视角一致（往返投影误差小于 {} 像素，高度差小于 {} m）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="159"/>
        <source>Interpolate nodata cells up to this many cells from valid ones; 0 leaves them empty.</source>
        <translation>对距有效格网不超过此格数的 nodata 格网进行插值；0 表示保持为空。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="160"/>
        <source>A folder for each view's height, confidence, σ and fused rasters (image geometry, the view's RPC attached).</source>
        <translation>存放各视角高度、置信度、σ 和融合后栅格的文件夹（影像几何，附带该视角的 RPC）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="164"/>
        <source>The outline of an image on the ground: its outer pixel corners localized through the image's RPC camera model at one height above the WGS84 ellipsoid (default the RPC's HEIGHT_OFF; a warning says when the height lies outside the RPC's validity range). &lt;b&gt;Input&lt;/b&gt;: a raster with an RPC, or another RPC file that overrides it. &lt;b&gt;Output&lt;/b&gt;: one polygon in EPSG:4326 with the file name, the height and the viewing angles at the image centre (zenith 0° = nadir; azimuth towards the satellite, clockwise from north).</source>
        <translation>影像在地面上的轮廓：通过影像的 RPC 相机模型，将外侧像素角点定位到 WGS84 椭球上方的某一高度（默认为 RPC 的 HEIGHT_OFF；高度超出 RPC 有效范围时给出警告）。&lt;b&gt;输入&lt;/b&gt;：带 RPC 的栅格，或覆盖其 RPC 的另一 RPC 文件。&lt;b&gt;输出&lt;/b&gt;：一个 EPSG:4326 多边形，含文件名、高度以及影像中心的观测角（天顶角 0° = 星下点；朝向卫星的方位角，自北顺时针）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="165"/>
        <source>A raster whose RPC GDAL reads (GeoTIFF RPC tag, .RPB or _RPC.TXT beside it, NITF RPC00B), or an image with a WHU-TLC .rpc of the same name beside it.</source>
        <translation>GDAL 能读取其 RPC 的栅格（GeoTIFF RPC 标签、同目录的 .RPB 或 _RPC.TXT、NITF RPC00B），或同目录有同名 WHU-TLC .rpc 文件的影像。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="25"/>
        <source>Read the RPC from this file instead: .RPB, _RPC.TXT, WHU-TLC .rpc, Pléiades / SPOT DIMAP RPC .XML.</source>
        <translation>改为从此文件读取 RPC：.RPB、_RPC.TXT、WHU-TLC .rpc、Pléiades / SPOT DIMAP RPC .XML。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="166"/>
        <source>Metres above the WGS84 ellipsoid; empty: the RPC&apos;s HEIGHT_OFF.</source>
        <translation>WGS84 椭球上方的米数；留空：RPC 的 HEIGHT_OFF。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="167"/>
        <source>One polygon in EPSG:4326 with the fields file, height, zenith and azimuth (degrees).</source>
        <translation>一个 EPSG:4326 多边形，字段为 file、height、zenith 和 azimuth（度）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="176"/>
        <source>Projects points through an image&apos;s RPC camera model. &lt;b&gt;Ground to image&lt;/b&gt;: points in any CRS, at a height from a field or a constant (metres above the WGS84 ellipsoid; default the RPC&apos;s HEIGHT_OFF), get the pixel coordinates col (to the right), row (down) and in_image. &lt;b&gt;Image to ground&lt;/b&gt;: pixel coordinates from two fields, or the point geometry&apos;s x and y, at that height become points in EPSG:4326 with lon, lat and height. Pixels follow the RPC convention, (0, 0) the centre of the top-left pixel, unless GDAL&apos;s corner convention (+0.5 px) is chosen. A field name the input already has gets a suffix (col_2).</source>
        <translation>通过影像的 RPC 相机模型投影点。&lt;b&gt;地面到影像&lt;/b&gt;：任意坐标系中的点，取字段或常数给出的高度（WGS84 椭球上方的米数；默认为 RPC 的 HEIGHT_OFF），得到像素坐标 col（向右）、row（向下）和 in_image。&lt;b&gt;影像到地面&lt;/b&gt;：来自两个字段或点几何 x、y 的像素坐标在该高度上转为 EPSG:4326 中的点，含 lon、lat 和 height。像素采用 RPC 约定，(0, 0) 为左上像素的中心，除非选择 GDAL 的角点约定（+0.5 像素）。输入中已有的字段名会加后缀（col_2）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="177"/>
        <source>Ground points in any CRS, or image points: x = column, y = row, or the two fields below.</source>
        <translation>任意坐标系中的地面点，或影像点：x = 列，y = 行，或用下面两个字段。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="178"/>
        <source>Ground to image adds col, row and in_image; image to ground makes points with lon, lat and height.</source>
        <translation>地面到影像添加 col、row 和 in_image；影像到地面生成含 lon、lat 和 height 的点。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="179"/>
        <source>Each point&apos;s height in metres above the WGS84 ellipsoid; empty: the constant height.</source>
        <translation>每个点在 WGS84 椭球上方的高度（米）；留空：使用常数高度。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="180"/>
        <source>Metres above the WGS84 ellipsoid, for every point when no height field is given; empty: the RPC&apos;s HEIGHT_OFF.</source>
        <translation>WGS84 椭球上方的米数，未给出高度字段时用于所有点；留空：RPC 的 HEIGHT_OFF。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="181"/>
        <source>Image to ground: the field with each point&apos;s column in pixels; empty: the geometry&apos;s x.</source>
        <translation>影像到地面：存放每个点列坐标（像素）的字段；留空：几何的 x。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="182"/>
        <source>Image to ground: the field with each point&apos;s row in pixels; empty: the geometry&apos;s y.</source>
        <translation>影像到地面：存放每个点行坐标（像素）的字段；留空：几何的 y。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="26"/>
        <source>Centre: (0, 0) is the centre of the top-left pixel, the RPC standard&apos;s convention. Corner: GDAL&apos;s, the centre convention + 0.5 px on both axes.</source>
        <translation>中心：(0, 0) 为左上像素的中心，即 RPC 标准的约定。角点：GDAL 的约定，即中心约定在两个轴上各加 0.5 像素。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="183"/>
        <source>Ground to image: the input points in their CRS with the new fields; image to ground: new points in EPSG:4326.</source>
        <translation>地面到影像：输入点（保持原坐标系）加上新字段；影像到地面：EPSG:4326 中的新点。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="202"/>
        <source>The same seed and parameters give byte-identical files.</source>
        <translation>相同的种子和参数生成逐字节相同的文件。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="203"/>
        <source>Width of every view in pixels.</source>
        <translation>每个视角的宽度（像素）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="204"/>
        <source>Height of every view in pixels.</source>
        <translation>每个视角的高度（像素）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="205"/>
        <source>Hills, mountains, urban blocks, or a mix of fields, villages, a town and woods.</source>
        <translation>丘陵、山地、城市街区，或农田、村庄、城镇和树林的混合。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="206"/>
        <source>Forward, nadir and backward along track (two views: forward and backward), then cross-track views.</source>
        <translation>沿轨前视、下视和后视（两个视角时：前视和后视），随后为旁向视角。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="207"/>
        <source>Metres per pixel of the nadir view: 2.1 as ZY-3, 0.5 as Pléiades.</source>
        <translation>下视视角每像素的米数：资源三号为 2.1，Pléiades 为 0.5。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="210"/>
        <source>A new or empty folder for the scene&apos;s files.</source>
        <translation>存放场景文件的新文件夹或空文件夹。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="227"/>
        <source>Trains the TC-SatMVS network on a folder in the WHU-TLC layout (train/ and, for validation, test/) with the paper&apos;s recipe: RMSprop, learning rate 1e-3 halved after epochs 6, 8 and 12, batch 1. Every epoch is validated and logged (log.csv, log.json, curves.png); best.pt and last.pt are weights for the network parameter of the DSM algorithms, and checkpoint.pt lets a canceled run resume. Real views of your own, with their height range, can be added self-supervised (no reference DSM needed) to adapt the network to real imagery. Needs PyTorch; uses a CUDA GPU when there is one.</source>
        <translation>按论文的方案在 WHU-TLC 格式的文件夹（train/，以及用于验证的 test/）上训练 TC-SatMVS 网络：RMSprop，学习率 1e-3，在第 6、8、12 轮后减半，批大小 1。每轮都进行验证并记录日志（log.csv、log.json、curves.png）；best.pt 和 last.pt 是 DSM 算法网络参数可用的权重，checkpoint.pt 可使取消的训练继续进行。可加入您自己的真实影像及其高程范围进行自监督训练（无需参考 DSM），使网络适应真实影像。需要 PyTorch；有 CUDA GPU 时使用 GPU。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="228"/>
        <source>A folder with train/ (and test/) in the WHU-TLC layout: image/, rpc/ and height/ per view; &apos;Synthetic multi-view scene&apos; and scripts/make_training_set.py make one.</source>
        <translation>WHU-TLC 格式、含 train/（和 test/）的文件夹：每个视角有 image/、rpc/ 和 height/；“合成多视场景”和 scripts/make_training_set.py 可生成这样的文件夹。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="229"/>
        <source>Passes over the training split (25 in the paper).</source>
        <translation>遍历训练集的轮数（论文中为 25）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="230"/>
        <source>RMSprop&apos;s starting rate, halved after epochs 6, 8 and 12.</source>
        <translation>RMSprop 的初始学习率，在第 6、8、12 轮后减半。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="231"/>
        <source>Samples per epoch; 0: the whole training split.</source>
        <translation>每轮的样本数；0：整个训练集。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="232"/>
        <source>Rows of a random reference window cut from each sample; 0: the whole sample (128 x 256 windows make training on a CPU practical).</source>
        <translation>从每个样本中裁取的随机参考窗口的行数；0：整个样本（128 x 256 的窗口使在 CPU 上训练可行）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="233"/>
        <source>Columns of that window; 0: the whole sample.</source>
        <translation>该窗口的列数；0：整个样本。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="234"/>
        <source>Test samples validated each epoch, spread through the split; 0: all.</source>
        <translation>每轮验证的测试样本数，均匀取自测试集；0：全部。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="235"/>
        <source>Seeds every random draw: the same seed and data train the same way.</source>
        <translation>为所有随机抽取设定种子：相同的种子和数据得到相同的训练。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="236"/>
        <source>auto: a CUDA GPU when PyTorch sees one, else the CPU.</source>
        <translation>auto：PyTorch 检测到 CUDA GPU 时使用 GPU，否则使用 CPU。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="237"/>
        <source>Fine-tune these weights (.pt, the shipped ones or your own) instead of starting from random ones.</source>
        <translation>在这些权重（.pt，随插件提供的或您自己的）基础上微调，而不是从随机权重开始。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="238"/>
        <source>Two or more images of one scene of your own, with RPCs and no reference DSM: every iteration adds a window of them, judged by how well the sources warped at the predicted heights match the reference.</source>
        <translation>您自己的同一场景的两幅或更多影像，带 RPC、无参考 DSM：每次迭代加入其中的一个窗口，以按预测高度变换后的源影像与参考影像的相似程度来评判。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="239"/>
        <source>The lowest surface height of the real scene, metres above the ellipsoid (required with real views).</source>
        <translation>真实场景的最低表面高度，椭球高，单位米（使用真实影像时必填）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="240"/>
        <source>The highest surface height of the real scene, metres above the ellipsoid (required with real views).</source>
        <translation>真实场景的最高表面高度，椭球高，单位米（使用真实影像时必填）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="241"/>
        <source>The weight of the real views&apos; photometric loss beside the labelled loss.</source>
        <translation>真实影像光度损失相对于有标注损失的权重。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="242"/>
        <source>Continue from checkpoint.pt in the output folder when there is one.</source>
        <translation>输出文件夹中有 checkpoint.pt 时从其继续。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="243"/>
        <source>Logs, checkpoints and weights (best.pt, last.pt).</source>
        <translation>日志、检查点和权重（best.pt、last.pt）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="286"/>
        <source>Two or more images of the same ground, each with an RPC (on the command line, repeat INPUTS=).</source>
        <translation>同一地面的两幅或更多影像，每幅带 RPC（命令行中重复 INPUTS=）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="293"/>
        <source>The view whose geometry leads; default the most nadir one. Every view serves as reference in turn for the height maps.</source>
        <translation>以其几何为准的视角；默认为最接近下视的视角。计算高度图时每个视角都轮流作为参考。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="294"/>
        <source>A .pt file from &apos;Train TC-SatMVS network&apos; or an adapted model; default the shipped weights.</source>
        <translation>由“训练 TC-SatMVS 网络”得到的 .pt 文件或适应后的模型；默认使用随插件提供的权重。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="299"/>
        <source>Fine-tune TC-SatMVS on random windows of these views before matching, self-supervised (no reference heights): 100 iterations take about 3 minutes on a 2-core CPU. 0: no adaptation.</source>
        <translation>匹配前在这些影像的随机窗口上以自监督方式微调 TC-SatMVS（无需参考高度）：100 次迭代在双核 CPU 上约需 3 分钟。0：不适应。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="300"/>
        <source>Save the adapted weights, to give as network weights for more of the same scene.</source>
        <translation>保存适应后的权重，可作为同一场景其他部分的网络权重使用。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="345"/>
        <source>The DSM&apos;s cell in metres; default {} times the reference view&apos;s ground sampling distance.</source>
        <translation>DSM 的格网尺寸（米）；默认为参考影像地面采样距离的 {} 倍。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="273"/>
        <source>Shift (2 parameters a view)</source>
        <translation>平移（每个视角 2 个参数）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="3"/>
        <source>Adjust RPCs (tie points, bias compensation)</source>
        <translation>调整 RPC（连接点，系统误差补偿）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="6"/>
        <source>The view held fixed when there are no control points; default the most nadir one.</source>
        <translation>无控制点时保持不变的视角；默认为最接近下视的视角。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="9"/>
        <source>A new or empty folder for one VRT per view and adjustment.json.</source>
        <translation>存放每个视角一个 VRT 和 adjustment.json 的新文件夹或空文件夹。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="10"/>
        <source>Canceled: nothing was written</source>
        <translation>已取消：未写出任何文件</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="14"/>
        <source>Adjusted views</source>
        <translation>调整后的视角</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="15"/>
        <source>Adjustment report (JSON)</source>
        <translation>平差报告（JSON）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="16"/>
        <source>Ground control point {}</source>
        <translation>地面控制点 {}</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="17"/>
        <source>{} ground control points</source>
        <translation>{} 个地面控制点</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="18"/>
        <source>Ground control points: the layer has no field {}</source>
        <translation>地面控制点：图层没有字段 {}</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="19"/>
        <source>{}: tie residual RMS {:.3f} px → {:.3f} px ({} observations)</source>
        <translation>{}：连接点残差均方根 {:.3f} 像素 → {:.3f} 像素（{} 个观测）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="20"/>
        <source>{}: no geometry</source>
        <translation>{}：没有几何</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="21"/>
        <source>{}: height, col and row must be numbers</source>
        <translation>{}：height、col 和 row 必须为数值</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="324"/>
        <source>Orient the views first</source>
        <translation>先对视角定向</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="358"/>
        <source>gaussian</source>
        <translation>高斯加权</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="104"/>
        <source>How the points make a cell&apos;s height: gaussian (default: the points within a cell of its centre, weighted by distance, so the surface at the centre, unbiased on slopes), the maximum in the cell (as the paper; it lies above the surface on slopes), the median or the mean.</source>
        <translation>点如何构成格网单元的高度：高斯加权（默认：距单元中心一个单元以内的点按距离加权，即中心处的地表高度，在坡面上无偏）、单元内的最大值（与论文相同；在坡面上会高于地表）、中位数或平均值。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="113"/>
        <source>Pixels of lower confidence are dropped; default the matcher&apos;s threshold from heightmaps.json, else GCCC&apos;s {}.</source>
        <translation>置信度较低的像素被剔除；默认使用 heightmaps.json 中记录的匹配方法阈值，否则使用 GCCC 的 {}。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="275"/>
        <source>The reference view, held fixed</source>
        <translation>参考视角，保持不变</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="276"/>
        <source>The views&apos; mean pointing (corrections smallest in total)</source>
        <translation>各视角的平均指向（改正量总和最小）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="277"/>
        <source>Tie points fix the views relative to each other, not to the ground. Reference: the reference view keeps its delivered RPC and the block sits where it points. Mean: every view is corrected, the corrections as small as possible in total, so the block sits where the views' average pointing puts it: with independent pointing errors of like size, 1/√n as far off on average.</source>
        <translation>连接点只确定各视角之间的相对关系，而不确定其与地面的关系。参考：参考视角保留其原始 RPC，区域网位于其指向的位置。平均：改正所有视角，使改正量总和尽量小，区域网位于各视角平均指向的位置：若各视角的指向误差相互独立且大小相近，平均偏差为前者的 1/√n。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="197"/>
        <source>Ideal (exact RPCs, one sun, Lambertian, Gaussian blur)</source>
        <translation>理想（精确 RPC、单一太阳、朗伯反射、高斯模糊）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="198"/>
        <source>Real (pointing errors, reflectance, detector, jitter, JPEG 2000)</source>
        <translation>真实（指向误差、反射特性、探测器、姿态抖动、JPEG 2000）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="201"/>
        <source>Generates a multi-view satellite scene with exact ground truth, to try the plugin without imagery and to train the network: terrain, water, roads, buildings and trees on a UTM grid, seen by pushbroom views from a 500 km orbit (forward +22°, nadir, backward −22° as ZY-3, then cross-track views), ray-cast with true occlusion, sun shading, shadows, blur and noise. &lt;b&gt;Realism&lt;/b&gt; Real adds what makes real views hard: RPCs that point off their camera, view-dependent reflectance, a detector's MTF, stripes, jitter, saturation, JPEG 2000. &lt;b&gt;Output folder&lt;/b&gt; (new or empty): view_i.tif, the height each pixel sees (height_i.tif), masks, visibility, dsm.tif, classes.tif, coverage.tif, scene.json and preview.png. The same seed gives byte-identical files.</source>
        <translation>生成带精确真值的多视卫星场景，用于在没有影像时试用插件和训练网络：UTM 格网上的地形、水体、道路、建筑和树木，由 500 km 轨道上的推扫视角观测（前视 +22°、下视、后视 −22°，同资源三号，随后为旁向视角），以光线投射渲染，含真实遮挡、太阳光照、阴影、模糊与噪声。&lt;b&gt;真实度&lt;/b&gt; “真实”加入使真实影像变难的因素：偏离相机的 RPC、随视角变化的反射、探测器的 MTF、条带、抖动、饱和与 JPEG 2000。&lt;b&gt;输出文件夹&lt;/b&gt;（新建或为空）：view_i.tif、每个像素所见的高度（height_i.tif）、掩膜、可见性、dsm.tif、classes.tif、coverage.tif、scene.json 和 preview.png。相同的种子生成逐字节相同的文件。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="208"/>
        <source>Ideal: every RPC is its camera&apos;s, one instant, a Lambertian world, a Gaussian PSF, 16-bit. Real: each RPC off its true camera by about a pixel (scene.json keeps the truth), Minnaert and specular reflectance, the detector&apos;s footprint and optics before sampling (aliasing), MTF restoration, column stripes, attitude jitter, 12-bit saturation, JPEG 2000 at 2.5 bits a pixel.</source>
        <translation>理想：每个 RPC 即其相机模型，同一时刻，朗伯世界，高斯点扩散函数，16 位。真实：每个 RPC 偏离其真实相机约一个像素（scene.json 保存真值），Minnaert 与镜面反射，采样前的探测器足迹与光学模糊（混叠），MTF 复原，列条带，姿态抖动，12 位饱和，每像素 2.5 比特的 JPEG 2000。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="209"/>
        <source>With Real: every view on another date, weeks to months apart: the sun moves (shadows too), vegetation, fields and water change brightness. Off: a same-pass set, seconds apart.</source>
        <translation>用于“真实”：每个视角来自不同日期，相隔数周到数月：太阳位置（及阴影）变化，植被、农田和水体亮度改变。关闭：同一轨道过境的影像，相隔数秒。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="218"/>
        <source>Realism</source>
        <translation>真实度</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="219"/>
        <source>Views from different dates</source>
        <translation>不同日期的视角</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="221"/>
        <source>Views from different dates need the Real realism</source>
        <translation>不同日期的视角需要“真实”真实度</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="224"/>
        <source>{}: its RPC points ({:+.2f}, {:+.2f}) px off its camera</source>
        <translation>{}：其 RPC 偏离相机 ({:+.2f}, {:+.2f}) 像素</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="67"/>
        <source>Canceled: no report was written</source>
        <translation>已取消：未写出报告</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="100"/>
        <source>The second half of 'Reconstruct DSM from views': height maps in image geometry, each with its view's RPC (as 'Estimate height maps' writes them, edited or not), are checked for consistency between views, turned into points and rasterized into a DSM (by default each cell a Gaussian-weighted mean of the points near its centre). Pixels below the minimum confidence are dropped; with TC-SatMVS's σ rasters, a pixel no other map agrees with is kept where the network is certain of it and no other map contradicts it. For unedited maps the DSM equals that of 'Reconstruct DSM from views'.</source>
        <translation>“由多视影像重建 DSM”的后半部分：影像几何下的高度图（各附其视角的 RPC，即“估计高度图”写出的结果，编辑与否均可）经视角间一致性检验后转为点，再栅格化为 DSM（默认每个格网取其中心附近点的高斯加权平均）。低于最小置信度的像素被舍弃；有 TC-SatMVS 的 σ 栅格时，没有其他高度图与之一致的像素，若网络对其有把握且无其他高度图与之矛盾，则予以保留。对未编辑的高度图，所得 DSM 与“由多视影像重建 DSM”的相同。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="352"/>
        <source>{}: file not found: {}</source>
        <translation>{}：找不到文件：{}</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="353"/>
        <source>RESOLUTION must be a positive number of metres, got {}</source>
        <translation>RESOLUTION 必须为正的米数，实际为 {}</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="354"/>
        <source>HEIGHT_MIN ({} m) must be below HEIGHT_MAX ({} m)</source>
        <translation>HEIGHT_MIN（{} 米）必须小于 HEIGHT_MAX（{} 米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="282"/>
        <source>Where the tiles are matched. Empty: here, one after the other. local: a dask cluster of worker processes on this machine, one a core (local:4 for four). An address such as tcp://host:8786: a running dask scheduler (its workers need this plugin, see the README, &apos;Scale-out&apos;). The result is the same.</source>
        <translation>在何处匹配各瓦片。留空：在本进程中逐个匹配。local：在本机启动一个 dask 集群，每个 CPU 核一个工作进程（local:4 表示四个）。地址（如 tcp://host:8786）：一个正在运行的 dask 调度器（其工作进程需安装本插件，见 README 的“Scale-out”一节）。结果相同。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="283"/>
        <source>Where finished tiles are kept, on storage every worker sees. A run stopped midway (canceled, killed, a crash) and started again with the same folder, or the same output without one, reuses them. Default: a hidden folder beside the output, removed once the run succeeds.</source>
        <translation>已完成瓦片的保存位置，须位于每个工作进程都能访问的存储上。中途停止的运行（取消、被终止或崩溃）以同一文件夹（或不指定文件夹时以同一输出）重新运行时，会复用这些瓦片。默认：输出旁的一个隐藏文件夹，运行成功后删除。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="330"/>
        <source>Dask scheduler (empty = in this process)</source>
        <translation>Dask 调度器（留空 = 在本进程中）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="331"/>
        <source>Work folder (finished tiles, for resumed runs)</source>
        <translation>工作文件夹（已完成的瓦片，用于续跑）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="344"/>
        <source>Bounds the matching tiles ({} x {} pixels, halved until their matching fits in half of this) and the blocks the fusion reads the height maps in.</source>
        <translation>限制匹配分块大小（{} x {} 像素，逐次减半，直到其匹配所需内存不超过此值的一半）以及融合时读取高度图的块大小。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="114"/>
        <source>Monoplot image points</source>
        <translation>影像点单片测图</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="115"/>
        <source>Orthoimages and measuring</source>
        <translation>正射影像与量测</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="116"/>
        <source>Measures in a single image: each image point (pixel coordinates of a view, from the point geometry&apos;s x = column and y = row, or from two fields) becomes the ground point where its line of sight through the RPC meets the DSM first, seen from the satellite, not a point at a constant height: a point on a roof lands on the roof. Output: 3-D points in the DSM&apos;s CRS with the input&apos;s fields, height (m above the ellipsoid), col, row and status: hit, outside the DSM, no intersection (the line of sight crosses only DSM holes) or outside the image.</source>
        <translation>在单张影像中量测：每个影像点（视图的像素坐标，取点几何的 x = 列、y = 行，或取两个字段）经 RPC 的视线从卫星方向首先与 DSM 相交处即为其地面点，而不是某一常数高程上的点：屋顶上的点落在屋顶上。输出：DSM 坐标系中的三维点，带输入字段、height（椭球高，米）、col、row 与 status：hit（命中）、outside the DSM（在 DSM 之外）、no intersection（视线只穿过 DSM 空洞）或 outside the image（在影像之外）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="117"/>
        <source>Points in pixel coordinates of the image: x = column, y = row (or the two fields below).</source>
        <translation>影像像素坐标中的点：x = 列，y = 行（或下面两个字段）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="118"/>
        <source>The view the points were measured in: a raster whose RPC GDAL reads.</source>
        <translation>量测这些点所用的视图：GDAL 能读取其 RPC 的栅格。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="119"/>
        <source>Heights above the WGS84 ellipsoid (metres), e.g. the output of Reconstruct DSM.</source>
        <translation>WGS84 椭球高（米），例如“由视图重建 DSM”的输出。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="120"/>
        <source>The field with each point&apos;s column in pixels; empty: the geometry&apos;s x.</source>
        <translation>每个点所在列（像素）的字段；留空：取几何的 x。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="121"/>
        <source>The field with each point&apos;s row in pixels; empty: the geometry&apos;s y.</source>
        <translation>每个点所在行（像素）的字段；留空：取几何的 y。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="122"/>
        <source>3-D points (x, y, height) in the DSM&apos;s CRS with the input&apos;s fields, height, col, row and status.</source>
        <translation>DSM 坐标系中的三维点（x、y、高程），带输入字段及 height、col、row、status。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="123"/>
        <source>Canceled: no points were written</source>
        <translation>已取消：未写出任何点</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="124"/>
        <source>Image points</source>
        <translation>影像点</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="126"/>
        <source>Column field (default geometry x)</source>
        <translation>列字段（默认取几何 x）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="127"/>
        <source>Row field (default geometry y)</source>
        <translation>行字段（默认取几何 y）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="128"/>
        <source>Ground points</source>
        <translation>地面点</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="129"/>
        <source>No raster layer given for DSM</source>
        <translation>未为 DSM 指定栅格图层</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="131"/>
        <source>Cubic (spline)</source>
        <translation>三次（样条）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="132"/>
        <source>Nearest neighbour</source>
        <translation>最邻近</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="133"/>
        <source>Orthorectify image</source>
        <translation>影像正射纠正</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="134"/>
        <source>Puts an image with an RPC camera model on the map: every cell of the output grid takes the DSM&apos;s height there, goes through the RPC into the image and is resampled (bilinear, cubic or nearest). All bands, their data type and nodata are kept. &lt;b&gt;True orthoimage&lt;/b&gt; (default): cells the surface hides from the view, found along each cell&apos;s line of sight, are nodata, where a plain RPC warp shows the ghost of the building or tree that hides them. Without a DSM a constant height is used (default the RPC&apos;s HEIGHT_OFF). Defaults: the view&apos;s GSD, the DSM&apos;s CRS or the scene&apos;s UTM zone. Tiled, memory-bounded.</source>
        <translation>将带 RPC 相机模型的影像放到地图上：输出格网的每个单元取该处的 DSM 高程，经 RPC 投影到影像中并重采样（双线性、三次或最邻近）。保留全部波段、其数据类型与无数据值。&lt;b&gt;真正射影像&lt;/b&gt;（默认）：沿每个单元的视线判定被地表遮挡、该视图看不到的单元设为无数据，而普通 RPC 重采样会在那里留下遮挡它们的建筑或树木的重影。没有 DSM 时使用常数高程（默认 RPC 的 HEIGHT_OFF）。默认：视图的 GSD、DSM 的坐标系或场景所在的 UTM 带。分块处理，内存受限。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="135"/>
        <source>A raster whose RPC GDAL reads (GeoTIFF RPC tag, .RPB or _RPC.TXT beside it, NITF RPC00B); every band is orthorectified.</source>
        <translation>GDAL 能读取其 RPC 的栅格（GeoTIFF RPC 标签、旁边的 .RPB 或 _RPC.TXT、NITF RPC00B）；每个波段都做正射纠正。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="139"/>
        <source>Output cell size in metres; empty: the view&apos;s ground sampling distance at the scene&apos;s height, to the centimetre.</source>
        <translation>输出单元大小（米）；留空：视图在场景高程处的地面采样间隔，精确到厘米。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="140"/>
        <source>A projected CRS (metres); empty: the DSM&apos;s CRS if projected, else the UTM zone of the image centre.</source>
        <translation>投影坐标系（米）；留空：DSM 的坐标系（若为投影坐标系），否则为影像中心所在的 UTM 带。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="141"/>
        <source>Bilinear (default), cubic spline, or nearest neighbour (keeps the image&apos;s values, for classes).</source>
        <translation>双线性（默认）、三次样条，或最邻近（保留影像原值，适用于类别）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="142"/>
        <source>With a DSM: cells the surface hides from the view (a visibility test along the line of sight) become nodata instead of a ghost image. Off: a plain RPC warp.</source>
        <translation>有 DSM 时：被地表遮挡、该视图看不到的单元（沿视线的可见性检验）设为无数据，而不是重影。关闭：普通 RPC 重采样。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="143"/>
        <source>The output is computed tile by tile within this memory.</source>
        <translation>输出在此内存内逐块计算。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="144"/>
        <source>A tiled GeoTIFF with overviews, every band of the input, its data type and nodata (0 for integer images without one).</source>
        <translation>分块 GeoTIFF，含金字塔、输入的每个波段、其数据类型与无数据值（无该值的整型影像用 0）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="145"/>
        <source>Canceled: no orthoimage was written</source>
        <translation>已取消：未写出正射影像</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="147"/>
        <source>Constant height without a DSM (m); default HEIGHT_OFF</source>
        <translation>无 DSM 时的常数高程（米）；默认 HEIGHT_OFF</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="148"/>
        <source>Cell size (m); default the view&apos;s GSD</source>
        <translation>单元大小（米）；默认视图的 GSD</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="149"/>
        <source>Output CRS; default the DSM&apos;s, else UTM</source>
        <translation>输出坐标系；默认取 DSM 的，否则 UTM</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="150"/>
        <source>Resampling</source>
        <translation>重采样</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="151"/>
        <source>True orthoimage: hidden cells nodata</source>
        <translation>真正射影像：被遮挡单元设为无数据</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="152"/>
        <source>Memory for a tile (GB)</source>
        <translation>每块内存（GB）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="153"/>
        <source>Orthoimage</source>
        <translation>正射影像</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="154"/>
        <source>{} x {} cells at {:.2f} m in {}: {:.1f}% with a value, {:.1f}% hidden</source>
        <translation>{} x {} 个 {:.2f} 米单元，坐标系 {}：{:.1f}% 有值，{:.1f}% 被遮挡</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="308"/>
        <source>A folder for each view&apos;s height map on the DSM&apos;s grid (one _height_ortho.tif a view): its pixels placed at their own heights, so that each view&apos;s heights can be compared with the DSM on the map.</source>
        <translation>用于存放每个视图在 DSM 格网上的高程图的文件夹（每个视图一个 _height_ortho.tif）：其像素按各自高程放置，以便在地图上将各视图的高程与 DSM 比较。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="341"/>
        <source>Height maps on the map folder</source>
        <translation>地图上的高程图文件夹</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="287"/>
        <source>Automatic: the matcher the shipped weights&apos; card takes for the reference view&apos;s ground sampling distance.</source>
        <translation>自动：使用随插件提供的权重的说明卡针对参考影像的地面采样距离所选择的匹配方法。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="269"/>
        <source>TC-SatMVS refining GCCC (the network searches around GCCC&apos;s heights; both averaged)</source>
        <translation>TC-SatMVS 精化 GCCC（网络在 GCCC 的高度附近搜索；两者取平均）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="310"/>
        <source>Automatic, by the shipped weights&apos; card for the reference view&apos;s ground sampling distance: {}; else GCCC.</source>
        <translation>自动：按随插件提供的权重说明卡针对参考影像的地面采样距离选择：{}；否则使用 GCCC。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="311"/>
        <source>no rule</source>
        <translation>无规则</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="347"/>
        <source>TC-SatMVS refining GCCC from {} m GSD</source>
        <translation>地面采样距离 {} m 起使用 TC-SatMVS 精化 GCCC</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="348"/>
        <source>TC-SatMVS from {} m</source>
        <translation>{} m 起使用 TC-SatMVS</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="349"/>
        <source>TC-SatMVS adapted to the views from {} m when adaptation iterations are given</source>
        <translation>给出适应迭代次数时，{} m 起使用适应这些影像后的 TC-SatMVS</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="288"/>
        <source>The band of every view that tie points and heights are matched on, from 1; 0 matches the mean of a view&apos;s bands (a multispectral image). A view without that band is named before any work.</source>
        <translation>各视角用于匹配连接点和高度的波段，从 1 开始；0 表示匹配该视角所有波段的平均（多光谱影像）。缺少该波段的视角会在开始计算前被指出。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="312"/>
        <source>Band to match (0 = the mean of all bands)</source>
        <translation>用于匹配的波段（0 = 所有波段的平均）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="289"/>
        <source>Rasters in each view&apos;s geometry, non-zero where the view must not be used (clouds, water, a product&apos;s black border): those pixels get no height. A view&apos;s nodata is never used either.</source>
        <translation>与各视角几何一致的栅格，非零处表示该视角不可使用（云、水体、产品的黑边）：这些像素不产生高度。视角的无数据值像素同样从不使用。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="5"/>
        <source>The tie points are sought there; the corrections go into each whole view&apos;s RPC. </source>
        <translation>连接点只在该范围内搜索；改正量写入每幅完整影像的 RPC。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="91"/>
        <source>Each height map is its view&apos;s window, with the RPC cropped to it. </source>
        <translation>每幅高度图为其影像的窗口，RPC 随之裁剪。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="146"/>
        <source>The orthoimage covers this extent, within the image&apos;s footprint (and the DSM). </source>
        <translation>正射影像覆盖该范围（限于影像覆盖区及 DSM 内）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="158"/>
        <source>The DSM covers the extent. </source>
        <translation>DSM 覆盖该范围。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="278"/>
        <source>From its vertical CRS (without one: EGM96 geoid)</source>
        <translation>按其垂直坐标系（无则为 EGM96 大地水准面）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="279"/>
        <source>Above the EGM96 geoid</source>
        <translation>EGM96 大地水准面以上</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="280"/>
        <source>Above the EGM2008 geoid</source>
        <translation>EGM2008 大地水准面以上</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="281"/>
        <source>Above the WGS84 ellipsoid</source>
        <translation>WGS84 椭球面以上</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="290"/>
        <source>Any DEM of the area (Copernicus GLO-30, SRTM, a national DEM), in any CRS, as CARS&apos;s initial elevation: the run searches the DEM&apos;s heights over the area instead of the RPCs&apos; kilometre-wide range, and each tile the DEM&apos;s heights over its own footprint, widened by the margin. A DEM that does not cover the area is named before any work.</source>
        <translation>该区域的任意 DEM（Copernicus GLO-30、SRTM、国家 DEM），任意坐标系，相当于 CARS 的初始高程：运行时搜索 DEM 在该区域的高程而非 RPC 的千米级范围，每个瓦片搜索 DEM 在其覆盖区上的高程并加上余量。不覆盖该区域的 DEM 会在任何计算之前报出。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="291"/>
        <source>Which heights the DEM holds; they are converted to ellipsoidal heights through PROJ&apos;s geoid grids. GLO-30 and SRTM hold geoid heights (EGM2008, EGM96), which files rarely say.</source>
        <translation>DEM 所含高程的类型；通过 PROJ 的大地水准面格网转换为椭球高。GLO-30 和 SRTM 为正高（EGM2008、EGM96），文件中很少注明。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="292"/>
        <source>Metres searched below and above the DEM&apos;s heights over each footprint: the DEM&apos;s own error and what its cells average away (towers, tall trees, what was built since). Raise it for a city of towers.</source>
        <translation>在每个覆盖区的 DEM 高程上下搜索的米数：DEM 自身误差及其格网平均掉的部分（塔楼、高树、之后新建的建筑）。高楼密集的城市请调大。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="315"/>
        <source>Any CRS; on the command line xmin,xmax,ymin,ymax [EPSG:code] (without a CRS: degrees of longitude and latitude).</source>
        <translation>任意坐标系；命令行中写作 xmin,xmax,ymin,ymax [EPSG:代码]（无坐标系时为经纬度）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="316"/>
        <source>EXTENT: the area of interest is empty</source>
        <translation>EXTENT：感兴趣区域为空</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="318"/>
        <source>The coarse DEM&apos;s heights</source>
        <translation>粗 DEM 的高程类型</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="319"/>
        <source>Margin around the coarse DEM&apos;s heights (m)</source>
        <translation>粗 DEM 高程的余量（米）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="343"/>
        <source>EXTENT has no CRS: read as degrees of longitude and latitude (EPSG:4326)</source>
        <translation>EXTENT 未给坐标系：按经纬度读取（EPSG:4326）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="351"/>
        <source>Only the part of each view that this extent reaches through its RPC over the height range is read and matched (as s2p&apos;s and CARS&apos;s roi), so a small area of a full scene costs about what the same area cut out beforehand costs. An extent that misses a view is named before any work. </source>
        <translation>只读取并匹配每幅影像中该范围经其 RPC 在高程范围内所能到达的部分（同 s2p 和 CARS 的 roi），因此整景中一小块区域的开销与事先裁出该区域相当。不覆盖某幅影像的范围会在任何计算之前报出。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="342"/>
        <source> Refining: GCCC's height of each pixel is the centre of the network's fine search, and the output height {:g} × GCCC's + {:g} × the refined + {:g} × the plain network's.</source>
        <translation> 精化：每个像素的 GCCC 高程作为网络精细搜索的中心，输出高程 = {:g} × GCCC 的 + {:g} × 精化的 + {:g} × 单独网络的。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="350"/>
        <source> The plain network&apos;s share from {:g} m GSD; below, the refined heights take it.</source>
        <translation> 单独网络的份额从 {:g} m GSD 起；低于此值时由精化高程承担。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="7"/>
        <source>Points whose geometry is the ground point (any CRS), with the fields height (m, in the vertical datum), image (the view&apos;s file name), col and row (pixels, RPC convention).</source>
        <translation>几何为地面点（任意坐标系）的点，带字段 height（米，按所选高程基准）、image（视图文件名）、col 和 row（像素，RPC 约定）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="8"/>
        <source>The control points&apos; heights.</source>
        <translation>控制点的高程。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="92"/>
        <source>Those of the minimum and maximum heights typed here; the height maps hold ellipsoidal heights, as their RPCs.</source>
        <translation>此处输入的最小和最大高程所用的基准；高度图本身为椭球高，与其 RPC 一致。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="136"/>
        <source>Heights in metres in a projected or geographic CRS, e.g. the output of Reconstruct DSM: above the WGS84 ellipsoid, or above the EGM96 or EGM2008 geoid where its CRS says so (converted). Empty: the constant height below.</source>
        <translation>投影或地理坐标系中以米为单位的高程，例如“由视图重建 DSM”的输出：WGS84 椭球高，或其坐标系注明时为 EGM96 或 EGM2008 大地水准面高（会被转换）。留空：使用下方的常数高程。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="137"/>
        <source>Metres in the vertical datum, used only without a DSM; empty: the RPC&apos;s HEIGHT_OFF.</source>
        <translation>按所选高程基准的米数，仅在没有 DSM 时使用；留空：RPC 的 HEIGHT_OFF。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="138"/>
        <source>The constant height&apos;s (a geoid height is converted at the image&apos;s centre).</source>
        <translation>常数高程所用的基准（大地水准面高在影像中心处换算）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="284"/>
        <source>WGS84 ellipsoidal heights (as the RPCs)</source>
        <translation>WGS84 椭球高（与 RPC 一致）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="285"/>
        <source>EGM2008 geoid heights (needs PROJ&apos;s us_nga_egm08_25 grid)</source>
        <translation>EGM2008 大地水准面高（需要 PROJ 的 us_nga_egm08_25 格网）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="295"/>
        <source>The lowest surface height to search, metres in the vertical datum; default the coarse DEM's, else the tie points' (their 1st percentile less half their spread, at least 100 m), within the RPCs' (HEIGHT_OFF − HEIGHT_SCALE, the highest over the views). A tight range is faster and safer.</source>
        <translation>要搜索的最低地表高程，按所选高程基准的米数；默认取粗 DEM 的，否则取连接点的（其第 1 百分位数减去其跨度的一半，至少 100 m），并限于 RPC 的范围（HEIGHT_OFF − HEIGHT_SCALE，各视图中的最大值）。范围越窄越快越可靠。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="296"/>
        <source>The highest surface height to search, metres in the vertical datum; default the coarse DEM&apos;s, else the tie points&apos; (their 99th percentile plus half their spread, at least 100 m), within the RPCs&apos; (HEIGHT_OFF + HEIGHT_SCALE, the lowest over the views).</source>
        <translation>要搜索的最高地表高程，按所选高程基准的米数；默认取粗 DEM 的，否则取连接点的（其第 99 百分位数加上其跨度的一半，至少 100 m），并限于 RPC 的范围（HEIGHT_OFF + HEIGHT_SCALE，各视图中的最小值）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="301"/>
        <source>The DSM&apos;s map CRS; default the UTM zone of the scene centre. Its heights: the vertical datum.</source>
        <translation>DSM 的平面坐标系；默认场景中心所在的 UTM 带。其高程：见高程基准。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="302"/>
        <source>The DSM&apos;s and the point cloud&apos;s heights, and the minimum and maximum heights typed here; the outputs&apos; CRS says which (compound with EGM96 or EGM2008 heights, or 3-D with ellipsoidal heights).</source>
        <translation>DSM 和点云的高程，以及此处输入的最小和最大高程；输出的坐标系会注明所用基准（含 EGM96 或 EGM2008 高程的复合坐标系，或含椭球高的三维坐标系）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="303"/>
        <source>The DSM GeoTIFF (float32, metres, nodata −9999, overviews), its CRS saying which heights it holds.</source>
        <translation>DSM GeoTIFF（float32，米，nodata −9999，金字塔），其坐标系注明所含高程的基准。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="304"/>
        <source>The fused points, LAS 1.4 or compressed LAZ by the file's name: each with its view's colour and intensity, its view's index (point source id and the extra dimension 'view') and, with the network, its height σ (extra dimension 'sigma', m); the CRS with its heights in the header.</source>
        <translation>融合后的点，按文件名为 LAS 1.4 或压缩的 LAZ：每个点带其视图的颜色和强度、视图编号（point source id 和附加维“view”），使用网络时还带高程 σ（附加维“sigma”，米）；文件头中写有含高程基准的坐标系。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="305"/>
        <source>A folder for four rasters on the DSM&apos;s grid: the points in each cell (_points), the spread of their heights in metres (_spread), the views that contributed as a bit mask (_views: bit i = view i of the summary) and the cells FILL_HOLES filled (_filled = 1).</source>
        <translation>用于存放 DSM 格网上四个栅格的文件夹：每个像元中的点数（_points）、其高程离散度（米，_spread）、参与贡献的视图位掩码（_views：第 i 位 = 摘要中的第 i 个视图）以及被 FILL_HOLES 填补的像元（_filled = 1）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="306"/>
        <source>Everything the run did and made, field by field; default beside the DSM.</source>
        <translation>本次运行所做和所产出的一切，逐字段列出；默认位于 DSM 旁。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="307"/>
        <source>A page that opens offline: the views&apos; footprints, angles and base-to-height ratios, the orientation, the matcher and why, coverage per view, the DSM and its quality layers, timings, memory and the qgis_process command that reproduces the run; its log beside it (.log).</source>
        <translation>可离线打开的页面：各视图的覆盖范围、角度和基高比，定向结果，所选匹配器及原因，各视图覆盖率，DSM 及其质量图层，耗时、内存以及可重现本次运行的 qgis_process 命令；日志位于其旁（.log）。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="334"/>
        <source>Point cloud (LAZ or LAS)</source>
        <translation>点云（LAZ 或 LAS）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="335"/>
        <source>LAZ files (*.laz);;LAS files (*.las)</source>
        <translation>LAZ 文件 (*.laz);;LAS 文件 (*.las)</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="336"/>
        <source>Quality layers folder</source>
        <translation>质量图层文件夹</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="337"/>
        <source>Run summary (JSON)</source>
        <translation>运行摘要（JSON）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="338"/>
        <source>Run report (HTML)</source>
        <translation>运行报告（HTML）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="339"/>
        <source>Vertical datum</source>
        <translation>高程基准</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="340"/>
        <source>Which heights: above the WGS84 ellipsoid (the RPCs&apos; own, the default) or above the EGM96 or EGM2008 geoid (as national DEMs, GLO-30 and SRTM; in France about 50 m below the ellipsoidal), converted through PROJ&apos;s geoid grids. </source>
        <translation>使用何种高程：WGS84 椭球高（RPC 自身的，默认）或 EGM96、EGM2008 大地水准面高（与国家 DEM、GLO-30 和 SRTM 相同；在法国约比椭球高低 50 米），通过 PROJ 的大地水准面格网转换。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="38"/>
        <source>As its CRS says (ellipsoidal without a vertical CRS)</source>
        <translation>按其坐标系所述（无高程坐标系时为椭球高）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="54"/>
        <source>Ellipsoidal heights, or geoid heights (EGM96, EGM2008) converted with PROJ&apos;s geoid grid; by default what the raster&apos;s CRS says (a DSM of this plugin says which), ellipsoidal where it says nothing.</source>
        <translation>椭球高，或用 PROJ 大地水准面格网转换的大地水准面高（EGM96、EGM2008）；默认按栅格坐标系所述（本插件的 DSM 会注明），未注明时为椭球高。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="63"/>
        <source>The DSM and the reference are compared in strips of rows within this memory, whatever their size (a full scene's 16,000² cells included); the figures are those of the whole grids.</source>
        <translation>DSM 与参考按行条带在此内存内比较，无论其大小（包括整景的 16,000² 个像元）；各项指标与整幅格网计算的相同。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="157"/>
        <source>Turns two or more satellite images with RPC camera models into a DSM. The views are first oriented to each other (tie points, RPC bias compensation); then every view serves as reference in turn and gets a height map, tile by tile, from a matcher: &lt;b&gt;TC-SatMVS&lt;/b&gt; (the network of Zhao et al. 2024), &lt;b&gt;GCCC&lt;/b&gt; (multi-image correlation after SAT-PP) or, by default, GCCC refined by the network. Heights consistent between views become points in the output CRS (default the scene&apos;s UTM zone), rasterized at {} times the GSD, in ellipsoidal or geoid heights. Every run writes an HTML report and a JSON summary. Optional: a LAZ/LAS point cloud, quality layers and each view&apos;s height maps. Needs PyTorch.</source>
        <translation>将两幅或多幅带 RPC 相机模型的卫星影像重建为 DSM。先对各视图相互定向（连接点、RPC 偏差补偿）；然后每个视图轮流作为参考，由匹配器逐瓦片生成高度图：&lt;b&gt;TC-SatMVS&lt;/b&gt;（Zhao 等 2024 的网络）、&lt;b&gt;GCCC&lt;/b&gt;（仿 SAT-PP 的多影像相关），或默认的由网络细化的 GCCC。各视图间一致的高程转为输出坐标系中的点（默认场景所在 UTM 带），以 {} 倍 GSD 栅格化，采用椭球高或大地水准面高。每次运行都会写出 HTML 报告和 JSON 摘要。可选：LAZ/LAS 点云、质量图层和各视图的高度图。需要 PyTorch。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="4"/>
        <source>Orients two or more views with RPCs to each other: tie points are matched between every pair of views by correlation guided by the RPCs, and a block adjustment corrects each view's RPC in image space — a shift or an affine (Grodecki &amp; Dial 2003) — with the reference view held fixed (or, with ANCHOR, every view corrected as little as possible in total). With ground control points the orientation is absolute and every view is corrected. &lt;b&gt;Output folder&lt;/b&gt;: one VRT per view over the untouched image, carrying the adjusted RPC (open it as the image), and adjustment.json with each view's parameters and its tie-point residuals before and after.</source>
        <translation>将两幅或多幅带 RPC 的视图相互定向：在每对视图间通过 RPC 引导的相关匹配连接点，区域网平差在像方校正每个视图的 RPC——平移或仿射（Grodecki &amp; Dial 2003）——参考视图保持不动（或使用 ANCHOR，使各视图的总校正量最小）。有地面控制点时为绝对定向，每个视图都被校正。&lt;b&gt;输出文件夹&lt;/b&gt;：每个视图一个 VRT，指向未改动的影像并带有平差后的 RPC（作为影像打开），以及 adjustment.json，含各视图的参数及其平差前后的连接点残差。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="11"/>
        <source>Reference view</source>
        <translation>参考视图</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="12"/>
        <source>Ground control points</source>
        <translation>地面控制点</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="31"/>
        <source>{} is deprecated and goes in the next version: use {}</source>
        <translation>{} 已弃用，将在下一版本移除：请使用 {}</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="70"/>
        <source>Class raster</source>
        <translation>分类栅格</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="71"/>
        <source>Region raster (evaluate where value ≥ REGION_MIN)</source>
        <translation>区域栅格（在值 ≥ REGION_MIN 处评估）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="107"/>
        <source>Confidences (same order)</source>
        <translation>置信度（相同顺序）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="108"/>
        <source>Height σ rasters (same order)</source>
        <translation>高程 σ 栅格（相同顺序）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="111"/>
        <source>Minimum confidence (default the matcher&apos;s)</source>
        <translation>最小置信度（默认取匹配器的）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="253"/>
        <source>Start from weights (fine-tuning)</source>
        <translation>从权重开始（微调）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="254"/>
        <source>Real views of one scene, unlabelled (self-supervised)</source>
        <translation>同一场景的真实视图，无标注（自监督）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="274"/>
        <source>Affine (6 parameters a view: translation, scale and shear, M_RPC2)</source>
        <translation>仿射（每视图 6 个参数：平移、缩放和剪切，M_RPC2）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="297"/>
        <source>Tie points between the views and a block adjustment of their RPCs before matching, as s2p and CARS do: delivered RPCs point a few tenths of a pixel to pixels apart, which costs correlation and puts each view&apos;s heights at another level. Off: the RPCs as delivered.</source>
        <translation>匹配前在视图间求连接点并对其 RPC 做区域网平差，与 s2p 和 CARS 相同：交付的 RPC 彼此相差零点几到数个像素，这会损害相关并使各视图的高程处于不同水平。关闭：按交付的 RPC 使用。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="298"/>
        <source>Shift: a translation in image space per view (RPC bias compensation, as s2p and CARS); affine: translation, scale and shear per view, for drifts across a long image.</source>
        <translation>平移：每个视图在像方的一个平移（RPC 偏差补偿，与 s2p 和 CARS 相同）；仿射：每个视图的平移、缩放和剪切，用于长条影像上的漂移。</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="313"/>
        <source>Masks, one per view in the views&apos; order</source>
        <translation>掩膜，每个视图一个，按视图顺序</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="314"/>
        <source>Area of interest</source>
        <translation>感兴趣区域</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="317"/>
        <source>Coarse DEM for the heights</source>
        <translation>用于高程的粗 DEM</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="321"/>
        <source>Network weights (default the shipped ones)</source>
        <translation>网络权重（默认使用随附的）</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="325"/>
        <source>Correction of each view&apos;s RPC</source>
        <translation>每个视图 RPC 的校正</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="326"/>
        <source>What holds the oriented views</source>
        <translation>定向后视图的基准</translation>
    </message>
    <message>
        <location filename="../build/i18n/strings.py" line="333"/>
        <source>Output CRS</source>
        <translation>输出坐标系</translation>
    </message>
</context>
</TS>
