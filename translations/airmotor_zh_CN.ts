<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>ProjectReport</name>
    <message>
        <location filename="../app/workbench/project_report.cpp" line="+70"/>
        <source>%1 (continued)</source>
        <translation>%1（续）</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Data sets</source>
        <translation>数据集</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The project has no data sets.</source>
        <translation>项目中没有数据集。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Table 1: the data sets.</source>
        <translation>表 1：数据集。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Data set</source>
        <translation>数据集</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Samples</source>
        <translation>样本数</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ts (s)</source>
        <translation>Ts (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Length (s)</source>
        <translation>时长 (s)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Inputs</source>
        <translation>输入</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Outputs</source>
        <translation>输出</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Data set %1: its inputs (below) and outputs (above).</source>
        <translation>数据集 %1：输入（下）与输出（上）。</translation>
    </message>
    <message>
        <location line="+50"/>
        <source>Models</source>
        <translation>模型</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The project has no trained models.</source>
        <translation>项目中没有已训练的模型。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Table 2: the models and their training (test MSE: one step ahead, on the test part, in the output&apos;s unit squared).</source>
        <translation>表 2：模型及其训练（测试 MSE：测试部分上的一步预测，单位为输出单位的平方）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Model</source>
        <translation>模型</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Type</source>
        <translation>类型</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>ny</source>
        <translation>ny</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nu</source>
        <translation>nu</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>nk</source>
        <translation>nk</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Parameters</source>
        <translation>参数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Epochs</source>
        <translation>训练轮数</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Time (s)</source>
        <translation>时间 (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Test MSE</source>
        <translation>测试 MSE</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>output %1</source>
        <translation>输出 %1</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Training of %1: mean square error per epoch (normalised units) above, the step size (mu or the learning rate) and the gradient norm below.</source>
        <translation>%1 的训练：上图为每轮均方误差（归一化单位），下图为步长（mu 或学习率）与梯度范数。</translation>
    </message>
    <message>
        <location line="-70"/>
        <source>input %1</source>
        <translation>输入 %1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Membership functions of %1, one plot per regressor over the range it was trained on.</source>
        <translation>%1 的隶属函数：每个回归量一幅图，范围为其训练范围。</translation>
    </message>
    <message>
        <location line="+70"/>
        <source>Validation</source>
        <translation>验证</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No model was validated in this session (Validation dock &gt; Validate).</source>
        <translation>本次会话中未验证任何模型（验证面板 &gt; 验证）。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>One step ahead (OSA: measured outputs in the regressors) and free run (MPO: the model&apos;s own outputs fed back) on the estimation and test parts of %1. Errors are e = y - prediction on the output&apos;s own scale.</source>
        <translation>在 %1 的辨识部分和测试部分上的一步预测（OSA：回归量中使用实测输出）与自由运行（MPO：反馈模型自身的输出）。误差 e = y - 预测值，以输出本身的量纲表示。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Warning: %1</source>
        <translation>警告：%1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Table 3: validation metrics</source>
        <translation>表 3：验证指标</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>Table 4: step metrics of each run</source>
        <translation>表 4：每次运行的阶跃指标</translation>
    </message>
    <message>
        <location line="-39"/>
        <source>One-step-ahead predictions against the measured output.</source>
        <translation>一步预测与实测输出的对比。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Free-run (MPO) predictions against the measured output.</source>
        <translation>自由运行（MPO）预测与实测输出的对比。</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>The five correlation tests of %1&apos;s OSA residuals on the test part, with the 95 % band (ee, ue, u2e, u2e2, eeu: %2).</source>
        <translation>%1 在测试部分上一步预测残差的五项相关性检验，含 95 % 置信带（ee、ue、u2e、u2e2、eeu：%2）。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>PI control</source>
        <translation>PI 控制</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The project has no control runs.</source>
        <translation>项目中没有控制运行。</translation>
    </message>
    <message numerus="yes">
        <location line="+4"/>
        <source>%n closed-loop run(s) of the PI controller with its limit stage; the speed and the setpoint above, the control signal with its limits below.</source>
        <translation>
            <numerusform>PI 控制器及其限幅环节的 %n 次闭环运行；上图为转速与设定值，下图为控制量及其限幅。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The step responses (above) and control signals (below) of every run.</source>
        <translation>每次运行的阶跃响应（上）与控制量（下）。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 on %2: %3 %</source>
        <translation>%1（%2）：%3 %</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Share of each run on a model spent outside the model&apos;s training data (its input or output outside the range it was trained on, or in a part of it that held under 1 % of the training samples), where the model&apos;s response is no evidence of the plant&apos;s: %1.</source>
        <translation>每次在模型上运行时处于模型训练数据之外的比例（其输入或输出超出训练范围，或落在训练样本不足 1 % 的区间内）；在这些地方模型的响应不能说明被控对象的行为：%1。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Air Motor Workbench report</source>
        <translation>气动马达工作台报告</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 data set(s), %2 model(s), %3 control run(s)</source>
        <translation>%1 个数据集，%2 个模型，%3 次控制运行</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../app/workbench/main_window_data.cpp" line="+38"/>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <location filename="../widgets/plot/plot_export.cpp" line="+216"/>
        <source>Export size</source>
        <translation>导出尺寸</translation>
    </message>
    <message>
        <location line="+6"/>
        <source> px</source>
        <translation> px</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Width of the plot in logical pixels (1/96 inch)</source>
        <translation>图表宽度，单位为逻辑像素（1/96 英寸）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Height of the plot in logical pixels (1/96 inch)</source>
        <translation>图表高度，单位为逻辑像素（1/96 英寸）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Width:</source>
        <translation>宽度：</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Height:</source>
        <translation>高度：</translation>
    </message>
    <message>
        <location line="+4"/>
        <source> dpi</source>
        <translation> dpi</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Resolution of the image: the PNG has width x dpi / 96 pixels across</source>
        <translation>图像分辨率：PNG 的横向像素数为 宽度 x dpi / 96</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Resolution:</source>
        <translation>分辨率：</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>%1 files (*.%2)</source>
        <translation>%1 文件 (*.%2)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Export plot</source>
        <translation>导出图表</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Export failed</source>
        <translation>导出失败</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Copy figure</source>
        <translation>复制图形</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Copy the figure as an image and as SVG, at the size and resolution of the last export</source>
        <translation>以上次导出的尺寸和分辨率，将图形复制为图像和 SVG</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export figure...</source>
        <translation>导出图形...</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Export as %1...</source>
        <translation>导出为 %1...</translation>
    </message>
    <message>
        <location filename="../widgets/plot/table_export.cpp" line="+59"/>
        <source>Save table</source>
        <translation>保存表格</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV 文件 (*.csv)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Save failed</source>
        <translation>保存失败</translation>
    </message>
    <message>
        <location filename="../app/workbench/project_session.cpp" line="+206"/>
        <source>Not every data set of the estimation group could be used again: %1</source>
        <translation>估计组中并非每个数据集都能再次使用：%1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The test data set %1 could not be used again.</source>
        <translation>无法再次使用测试数据集 %1。</translation>
    </message>
</context>
<context>
    <name>ReportDocument</name>
    <message>
        <location filename="../widgets/report/report_document.cpp" line="+83"/>
        <source>Figure %1</source>
        <extracomment>a figure&apos;s caption in a report, e.g. &quot;Figure 3: the step responses&quot;</extracomment>
        <translation>图 %1</translation>
    </message>
</context>
<context>
    <name>airmotor::AcquisitionDock</name>
    <message>
        <location filename="../app/docks/acquisition_dock.cpp" line="+34"/>
        <source>Design...</source>
        <translation>设计...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Parameters...</source>
        <translation>参数...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Real time (paced like the rig)</source>
        <translation>实时（按试验台节拍运行）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Start</source>
        <translation>开始</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Hardware…</source>
        <translation>硬件…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The plant to excite: the simulated air motor at a preset, or Hardware… for a rig behind a Modbus or Firmata backend</source>
        <translation>要激励的被控对象：预设参数下的仿真气动马达，或选择“硬件…”以使用 Modbus 或 Firmata 后端连接的试验台</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+3"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Seeds the simulator&apos;s noise and supply fluctuation</source>
        <translation>仿真器噪声和气源波动的随机种子</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sample time of the record, in seconds</source>
        <translation>记录的采样时间，单位为秒</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Length of the record, in seconds</source>
        <translation>记录的时长，单位为秒</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pace the simulation in real time, one sample per sample time, as a rig would run</source>
        <translation>按实时节拍运行仿真，每个采样时间一个样本，与试验台一致</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open the excitation designer to choose the input signal u</source>
        <translation>打开激励信号设计器以选择输入信号 u</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Start the acquisition and record u and y (Ctrl+R)</source>
        <translation>开始采集并记录 u 和 y（Ctrl+R）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the acquisition; the samples so far are kept (Ctrl+Shift+R)</source>
        <translation>停止采集；已采集的样本将保留（Ctrl+Shift+R）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Edit every parameter of the simulated rig and save it as a preset</source>
        <translation>编辑仿真试验台的全部参数并保存为预设</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Plant</source>
        <translation>被控对象</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Excitation</source>
        <translation>激励信号</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sample time</source>
        <translation>采样时间</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Duration</source>
        <translation>时长</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Seed</source>
        <translation>随机种子</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Excitation for the acquisition</source>
        <translation>采集用激励信号</translation>
    </message>
    <message>
        <location line="+192"/>
        <source>%1 from %2 to %3</source>
        <translation>%1，从 %2 到 %3</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Excitation: %1</source>
        <translation>激励信号：%1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Connect to the rig first (%1).</source>
        <translation>请先连接试验台（%1）。</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>acquisition %1</source>
        <translation>采集 %1</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Recording to %1</source>
        <translation>正在记录到 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Recording to %1 in %2</source>
        <translation>正在记录到 %2 中的 %1</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Recorded %1 samples to %2</source>
        <translation>已记录 %1 个样本到 %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> (%1 samples overran their deadline)</source>
        <translation>（%1 个样本超出了时限）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Stopped after %1 samples; they are in %2</source>
        <translation>在 %1 个样本后停止；样本保存在 %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Failed: %1. The %2 samples before it are in %3</source>
        <translation>失败：%1。此前的 %2 个样本保存在 %3</translation>
    </message>
</context>
<context>
    <name>airmotor::AnfisDock</name>
    <message>
        <location filename="../app/docks/anfis_dock.cpp" line="+50"/>
        <source>Load model...</source>
        <translation>加载模型...</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+406"/>
        <source>Refit consequents</source>
        <translation>重新拟合结论参数</translation>
    </message>
    <message>
        <location line="-405"/>
        <source>Undo</source>
        <translation>撤销</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Redo</source>
        <translation>重做</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save as .fis...</source>
        <translation>另存为 .fis...</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+322"/>
        <source>Train an ANFIS model (Training dock) or load one.</source>
        <translation>训练一个 ANFIS 模型（训练面板）或加载一个。</translation>
    </message>
    <message>
        <location line="-316"/>
        <source>Continue hybrid training</source>
        <translation>继续混合训练</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+4"/>
        <source> epochs</source>
        <translation> 轮</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>More epochs of Jang&apos;s hybrid learning from the model as edited; the test part is the checking data</source>
        <translation>从编辑后的模型继续若干轮 Jang 混合学习；测试部分作为检验数据</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stop the training; the best parameters so far are kept</source>
        <translation>停止训练；保留迄今为止最好的参数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The ANFIS model to edit (a copy: the trained one stays as it was)</source>
        <translation>要编辑的 ANFIS 模型（副本：训练得到的模型保持不变）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Open an ANFIS model saved as .fis or JSON</source>
        <translation>打开以 .fis 或 JSON 保存的 ANFIS 模型</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Least-squares consequents for the membership functions as they are now, on the estimation part</source>
        <translation>在辨识部分上，针对当前隶属函数用最小二乘法求结论参数</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save the edited model as a MATLAB/Octave .fis file</source>
        <translation>将编辑后的模型保存为 MATLAB/Octave .fis 文件</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Undo the last edit of the membership functions or consequents</source>
        <translation>撤销对隶属函数或结论参数的上一次编辑</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Redo the edit just undone</source>
        <translation>重做刚刚撤销的编辑</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Epochs of hybrid training (least squares and gradient) to run</source>
        <translation>要运行的混合训练轮数（最小二乘与梯度）</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Membership functions</source>
        <translation>隶属函数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Surface</source>
        <translation>曲面</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>Training...</source>
        <translation>正在训练...</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>Training: epoch %1...</source>
        <translation>训练：第 %1 轮...</translation>
    </message>
    <message numerus="yes">
        <location line="+12"/>
        <source>Hybrid training, %n epoch(s)</source>
        <translation>
            <numerusform>混合训练，%n 轮</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Training: %1 (best checking epoch %2).</source>
        <translation>训练：%1（最佳检验轮次 %2）。</translation>
    </message>
    <message>
        <location line="+139"/>
        <source>input %1</source>
        <translation>输入 %1</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>%1 rules. Open or record a data set to see the fit.</source>
        <translation>%1 条规则。打开或记录一个数据集以查看拟合效果。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>diverges</source>
        <translation>发散</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 rules. Fit on the test part: one step ahead %2, free run %3.</source>
        <translation>%1 条规则。测试部分上的拟合：一步预测 %2，自由运行 %3。</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Drag MF %1 of input %2</source>
        <translation>拖动输入 %2 的隶属函数 %1</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Not a valid value: %1</source>
        <translation>无效的数值：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>type a number</source>
        <translation>请输入一个数字</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Edit MF %1 of input %2</source>
        <translation>编辑输入 %2 的隶属函数 %1</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Save ANFIS</source>
        <translation>保存 ANFIS</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fuzzy inference system (*.fis)</source>
        <translation>模糊推理系统 (*.fis)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Saved %1</source>
        <translation>已保存 %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Load ANFIS</source>
        <translation>加载 ANFIS</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ANFIS models (*.fis *.json)</source>
        <translation>ANFIS 模型 (*.fis *.json)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 is not an ANFIS model.</source>
        <translation>%1 不是 ANFIS 模型。</translation>
    </message>
</context>
<context>
    <name>airmotor::AnfisSurface</name>
    <message>
        <location filename="../widgets/anfis/anfis_surface.cpp" line="+23"/>
        <source>The input along the horizontal axis</source>
        <translation>沿横轴的输入</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The input along the vertical axis</source>
        <translation>沿纵轴的输入</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Across</source>
        <translation>横轴</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Up</source>
        <translation>纵轴</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>The model&apos;s output over two inputs, the others at the middle of their ranges</source>
        <translation>模型输出随两个输入的变化，其余输入取其范围中点</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>input %1</source>
        <translation>输入 %1</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>one input: its membership functions tell it all</source>
        <translation>只有一个输入：其隶属函数已说明一切</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>choose two different inputs</source>
        <translation>请选择两个不同的输入</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Other inputs held at the middle of their ranges: %1</source>
        <translation>其余输入保持在其范围中点：%1</translation>
    </message>
</context>
<context>
    <name>airmotor::AnfisTables</name>
    <message>
        <location filename="../widgets/anfis/anfis_tables.cpp" line="+20"/>
        <source>a (half width)</source>
        <translation>a（半宽）</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>b (slope)</source>
        <translation>b（斜率）</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+3"/>
        <source>c (centre)</source>
        <translation>c（中心）</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>sigma (width)</source>
        <translation>sigma（宽度）</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+4"/>
        <source>a (left foot)</source>
        <translation>a（左脚）</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>b (peak)</source>
        <translation>b（峰值）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>c (right foot)</source>
        <translation>c（右脚）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>b (left shoulder)</source>
        <translation>b（左肩）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>c (right shoulder)</source>
        <translation>c（右肩）</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>d (right foot)</source>
        <translation>d（右脚）</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Input</source>
        <translation>输入</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>MF</source>
        <translation>隶属函数</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>p1</source>
        <translation>p1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>p2</source>
        <translation>p2</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>p3</source>
        <translation>p3</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>p4</source>
        <translation>p4</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>gbellmf: a (width), b (slope), c (centre); gaussmf: sigma, c; trimf: a, b, c; trapmf: a, b, c, d. Type to edit.</source>
        <translation>gbellmf：a（宽度）、b（斜率）、c（中心）；gaussmf：sigma、c；trimf：a、b、c；trapmf：a、b、c、d。直接输入即可编辑。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>If input 1 is MF i1 and ... then y = p . [x, 1]</source>
        <translation>如果输入 1 属于隶属函数 i1 且 ……，则 y = p . [x, 1]</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Save table as CSV...</source>
        <translation>将表格保存为 CSV...</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>The rules as sentences: each rule&apos;s premise and its linear consequent</source>
        <translation>以句子表示的规则：每条规则的前件及其线性后件</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Membership functions</source>
        <translation>隶属函数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rules</source>
        <translation>规则</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rules as text</source>
        <translation>规则文本</translation>
    </message>
    <message>
        <location line="+46"/>
        <source>%1 MF</source>
        <translation>%1 隶属函数</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>× %1</source>
        <translation>× %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>r (constant)</source>
        <translation>r（常数）</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Rule %1: %2</source>
        <translation>规则 %1：%2</translation>
    </message>
</context>
<context>
    <name>airmotor::ControlDock</name>
    <message>
        <location filename="../app/docks/control_dock.cpp" line="+55"/>
        <source>Load model...</source>
        <translation>加载模型...</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Paced (real time)</source>
        <translation>按节拍（实时）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Start</source>
        <translation>开始</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Clear runs</source>
        <translation>清除运行记录</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Compare with</source>
        <translation>比较对象</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Add a model saved as JSON or .fis as a plant</source>
        <translation>将以 JSON 或 .fis 保存的模型添加为被控对象</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Proportional gain, input units per output unit. The air motor&apos;s speed falls as its input count rises in the low region, so its gains are negative.</source>
        <translation>比例增益，单位为输入单位/输出单位。在低速区气动马达的转速随输入计数增大而下降，因此其增益为负。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Integral gain, input units per output unit and second (same sign as Kp)</source>
        <translation>积分增益，单位为输入单位/（输出单位·秒）（与 Kp 同号）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The speed to reach: a step from rest at t = 0</source>
        <translation>要达到的转速：在 t = 0 时从静止开始的阶跃</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Actuator limit: L for |u| &lt;= L, a share of the travel from rest such as 33% (the study&apos;s), or a range LO:HI, in the plant&apos;s input units</source>
        <translation>执行器限幅：L 表示 |u| &lt;= L，也可为从静止点起行程的百分比，如 33%（研究中的取值），或范围 LO:HI，单位为被控对象的输入单位</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The integral runs on while the actuator is limited</source>
        <translation>执行器限幅期间积分器继续累积</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Conditional integration: held while it would push further into the limit</source>
        <translation>条件积分：当积分会使输出进一步进入限幅时暂停积分</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Back-calculation: the integral is pulled back by (u - v) / Tt</source>
        <translation>反算法：积分按 (u - v) / Tt 回拉</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>How the integral is kept from winding up while u is limited</source>
        <translation>在 u 被限幅时如何防止积分饱和（抗积分饱和）</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+3"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Ti / 2</source>
        <translation>Ti / 2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Back-calculation tracking time constant; 0 takes Ti / 2</source>
        <translation>反算法的跟踪时间常数；0 表示取 Ti / 2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Length of the run</source>
        <translation>运行时长</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pace the loop to the plant&apos;s sample time, as on the rig; off runs as fast as the plant computes</source>
        <translation>按被控对象的采样时间节拍运行回路，与试验台一致；关闭时则以最快计算速度运行</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>none: a step to the setpoint</source>
        <translation>无：阶跃到设定值</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The setpoint over time instead of one step: steps:0=100,5=300 (held from each time, s), ramp:0=0,4=200 (linear between the points), staircase:190,450,610/8 (each level for 8 s; the duration becomes at least its length). Empty: a step to the setpoint</source>
        <translation>随时间变化的设定值，代替单次阶跃：steps:0=100,5=300（自各时刻起保持，单位 s），ramp:0=0,4=200（各点之间线性变化），staircase:190,450,610/8（每级保持 8 s；运行时长至少为其总长）。留空：阶跃到设定值</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Seeds the simulator&apos;s noise and supply fluctuation</source>
        <translation>仿真器噪声和气源波动的随机种子</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Run a step response from rest with these settings (F5)</source>
        <translation>以这些设置从静止开始运行阶跃响应（F5）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop after the current sample; the plant is left safe (Shift+F5)</source>
        <translation>在当前采样后停止；被控对象保持在安全状态（Shift+F5）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Remove every kept run from the plot and the table</source>
        <translation>从图表和表格中移除所有保留的运行</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Copy table</source>
        <translation>复制表格</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tab-separated, for a spreadsheet or a report</source>
        <translation>制表符分隔，用于电子表格或报告</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Plant</source>
        <translation>被控对象</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Setpoint</source>
        <translation>设定值</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Limit</source>
        <translation>限幅</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Duration</source>
        <translation>时长</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Seed</source>
        <translation>随机种子</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Profile</source>
        <translation>设定值曲线</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Plant and step</source>
        <translation>被控对象与阶跃</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Kp</source>
        <translation>Kp</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Ki</source>
        <translation>Ki</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Anti-windup</source>
        <translation>抗积分饱和</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tt</source>
        <translation>Tt</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Closed-loop validation: run the last run&apos;s controller (gains, anti-windup, setpoint and its limits in counts) on this plant too, overlay it, and give how closely the last run&apos;s response follows it (closed-loop fit %). Is the test bed to be trusted?</source>
        <translation>闭环验证：将上次运行的控制器（增益、抗饱和、设定值及其以计数表示的限幅）也在此对象上运行，叠加显示，并给出上次运行的响应与之的吻合程度（闭环拟合 %）。试验台是否可信？</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The plant to compare the last run with</source>
        <translation>与上次运行比较的对象</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>PI controller</source>
        <translation>PI 控制器</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Save table as CSV...</source>
        <translation>将表格保存为 CSV...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Write the step metrics of every run to a CSV file</source>
        <translation>将所有运行的阶跃指标写入 CSV 文件</translation>
    </message>
    <message numerus="yes">
        <location line="+35"/>
        <source>Copied the table (%n run(s)).</source>
        <translation>
            <numerusform>已复制表格（%n 次运行）。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+201"/>
        <source>The relay test runs the plant as fast as it computes: choose the simulator or an identified model of the rig, not the rig itself.</source>
        <translation>继电器试验以被控对象的最快计算速度运行：请选择仿真器或试验台的辨识模型，而不是试验台本身。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>A schedule is tuned on a simulated plant or a model, not on the rig; choose the simulator or an identified model of it.</source>
        <translation>增益调度表只能在仿真被控对象或模型上整定，不能在试验台上整定；请选择仿真器或其辨识模型。</translation>
    </message>
    <message>
        <location filename="../app/docks/control_plant_catalogue.cpp" line="+107"/>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Its input is clipped to the range it was trained on, %1 .. %2, before it enters the model.</source>
        <translation>其输入在进入模型之前被限制在训练时的范围 %1 .. %2 内。</translation>
    </message>
    <message>
        <location line="-71"/>
        <source>Model: %1</source>
        <translation>模型：%1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Identified %1 model at Ts %2 s, with the actuator range and rest value of the plant its data came from.</source>
        <translation>在 Ts %2 s 下辨识得到的 %1 模型，采用其数据来源被控对象的执行器范围和静止值。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Identified %1 model at Ts %2 s; its data records no actuator, so its actuator range is the input range it was trained on.</source>
        <translation>在 Ts %2 s 下辨识得到的 %1 模型；其数据未记录执行器，因此其执行器范围即训练时的输入范围。</translation>
    </message>
    <message>
        <location filename="../app/docks/control_dock.cpp" line="-91"/>
        <source>Load model</source>
        <translation>加载模型</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Models (*.json *.fis)</source>
        <translation>模型 (*.json *.fis)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Sample time of the model</source>
        <translation>模型的采样时间</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 does not record the sample time the model was identified at.
Sample time (s):</source>
        <translation>%1 未记录模型辨识时的采样时间。
采样时间 (s)：</translation>
    </message>
    <message>
        <location filename="../app/docks/control_plant_catalogue.cpp" line="+13"/>
        <source>Hardware…</source>
        <translation>硬件…</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Ts %1 s; u in %2 .. %3 %4 (at rest %5); y in %6 .. %7 %8. %9</source>
        <translation>Ts %1 s；u 在 %2 .. %3 %4 之间（静止时 %5）；y 在 %6 .. %7 %8 之间。%9</translation>
    </message>
    <message>
        <location filename="../app/docks/control_dock.cpp" line="+52"/>
        <source>The plant in the loop: the simulated air motor at a preset, or an identified model (trained in the Training dock or loaded from a file) run as a plant.
%1</source>
        <translation>回路中的被控对象：预设参数下的仿真气动马达，或作为被控对象运行的辨识模型（在训练面板中训练或从文件加载）。
%1</translation>
    </message>
    <message>
        <location filename="../app/docks/control_dock_runs.cpp" line="+36"/>
        <location filename="../app/docks/control_dock_settings.cpp" line="+20"/>
        <source>Choose a plant first.</source>
        <translation>请先选择被控对象。</translation>
    </message>
    <message>
        <location filename="../app/docks/control_dock_settings.cpp" line="+9"/>
        <source>%1 .. %2 %3</source>
        <translation>%1 .. %2 %3</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The range of the limit stage</source>
        <translation>限幅环节的范围</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>invalid</source>
        <translation>无效</translation>
    </message>
    <message>
        <location line="+47"/>
        <source>Setpoint profile %1</source>
        <translation>设定值曲线 %1</translation>
    </message>
    <message>
        <location filename="../app/docks/control_run_history.cpp" line="+127"/>
        <source>Run %1: Kp %2, Ki %3, %4</source>
        <translation>运行 %1：Kp %2，Ki %3，%4</translation>
    </message>
    <message>
        <location filename="../app/docks/control_dock_runs.cpp" line="-3"/>
        <location line="+226"/>
        <source>A run is going; stop it first.</source>
        <translation>正在运行；请先停止。</translation>
    </message>
    <message>
        <location line="-225"/>
        <source>A relay test is going; cancel it first.</source>
        <translation>继电器试验正在进行；请先取消。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Connect to the rig first (%1).</source>
        <translation>请先连接试验台（%1）。</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Warning: the schedule&apos;s operating points are in %1, the plant measures %2. </source>
        <translation>警告：调度表的工作点以 %1 为单位，而被控对象的测量单位为 %2。 </translation>
    </message>
    <message>
        <location line="+37"/>
        <source>%1 (control run &apos;%2&apos;)</source>
        <translation>%1（控制运行 &apos;%2&apos;）</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>%1 on %2; recording to %3</source>
        <translation>%1 在 %2 上；正在记录到 %3</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>Relay test (running)</source>
        <translation>继电器试验（进行中）</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>The run recorded nothing: %1</source>
        <translation>本次运行未记录任何数据：%1</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>at %1 s to %2: overshoot %3 %, ITAE %4</source>
        <translation>%1 s 时阶跃到 %2：超调量 %3 %，ITAE %4</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Steps of %1: %2.</source>
        <translation>%1 的各阶跃：%2。</translation>
    </message>
    <message>
        <location filename="../app/docks/control_run_history.cpp" line="+14"/>
        <source>%1 completed: overshoot %2 %, ITAE %3; %4 samples in %5</source>
        <translation>%1 已完成：超调量 %2 %，ITAE %3；%4 个样本保存在 %5</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 stopped after %2 s; the plant was left safe. %3 samples in %4</source>
        <translation>%1 在 %2 s 后停止；被控对象保持安全。%3 个样本保存在 %4</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 failed: %2. The plant was left safe; the %3 samples before it are in %4</source>
        <translation>%1 失败：%2。被控对象保持安全；此前的 %3 个样本保存在 %4</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Warning: %1 % of the run drove the model where its training data was not (outside its range, or where the data hardly went): its response there is a guess. %2</source>
        <translation>警告：运行的 %1 % 将模型驱动到其训练数据未覆盖之处（超出其范围，或数据几乎未到达之处）：模型在那里的响应只是猜测。%2</translation>
    </message>
    <message>
        <location line="-86"/>
        <source>Run %1</source>
        <translation>运行 %1</translation>
    </message>
    <message>
        <location line="-48"/>
        <source>
Setpoint profile %1</source>
        <translation>
设定值曲线 %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>
Gain schedule on the %1: %2</source>
        <translation>
基于%1的增益调度：%2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>measurement</source>
        <translation>测量值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>setpoint</source>
        <translation>设定值</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>%1
Recorded in %2</source>
        <translation>%1
记录于 %2</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>completed</source>
        <translation>已完成</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>stopped</source>
        <translation>已停止</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>failed</source>
        <translation>失败</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Run %1: schedule %2, %3</source>
        <translation>运行 %1：增益调度 %2，%3</translation>
    </message>
    <message>
        <location filename="../app/docks/control_dock_runs.cpp" line="+15"/>
        <source>Cleared the runs; their records stay in %1</source>
        <translation>已清除运行；其记录仍保存在 %1</translation>
    </message>
    <message>
        <location filename="../app/docks/control_dock_settings.cpp" line="+105"/>
        <source>Gains are suggested for a simulated plant or a model, not for the rig; choose the simulator or an identified model of it.</source>
        <translation>增益建议仅适用于仿真被控对象或模型，不适用于试验台；请选择仿真器或其辨识模型。</translation>
    </message>
    <message>
        <location filename="../app/docks/control_dock_runs.cpp" line="+10"/>
        <source>Run the loop once first: the comparison repeats it.</source>
        <translation>请先运行一次回路：比较会重复该运行。</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>No plant %1 to compare with.</source>
        <translation>没有可比较的对象 %1。</translation>
    </message>
    <message>
        <location line="+56"/>
        <source>Closed-loop fit of %1 (%2) against %3 (%4): %5 %</source>
        <translation>%1（%2）相对于 %3（%4）的闭环拟合：%5 %</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The comparison run could not be compared with %1.</source>
        <translation>比较运行无法与 %1 比较。</translation>
    </message>
</context>
<context>
    <name>airmotor::ControlRelayPanel</name>
    <message>
        <location filename="../app/docks/control_relay_panel.cpp" line="+18"/>
        <source>Relay test</source>
        <translation>继电器试验</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+116"/>
        <source>Run relay test</source>
        <translation>运行继电器试验</translation>
    </message>
    <message>
        <location line="-115"/>
        <source>Apply</source>
        <translation>应用</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tyreus-Luyben</source>
        <translation>Tyreus-Luyben 法</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ziegler-Nichols</source>
        <translation>Ziegler-Nichols 法</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>SIMC</source>
        <translation>SIMC</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The PI rule applied to Ku and Pu. Tyreus-Luyben: Kp = Ku / 3.2, Ti = 2.2 Pu (calm). Ziegler-Nichols: Kp = 0.45 Ku, Ti = Pu / 1.2 (fast, oscillatory). SIMC: Skogestad&apos;s rule on the first-order-plus-dead-time model the test implies</source>
        <translation>应用于 Ku 和 Pu 的 PI 整定规则。Tyreus-Luyben：Kp = Ku / 3.2，Ti = 2.2 Pu（平稳）。Ziegler-Nichols：Kp = 0.45 Ku，Ti = Pu / 1.2（快速，振荡明显）。SIMC：基于该试验所得一阶加纯滞后模型的 Skogestad 整定规则</translation>
    </message>
    <message>
        <location line="+6"/>
        <location line="+9"/>
        <source>auto</source>
        <translation>自动</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>The relay&apos;s step d about the input that holds the setpoint, input units; auto: 10 % of the limit&apos;s span</source>
        <translation>继电器围绕维持设定值所需输入的切换幅值 d，单位为输入单位；自动：限幅范围的 10 %</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>The relay switches only when the error passes ± this, output units, so that noise cannot chatter it; auto: 3 standard deviations of the noise</source>
        <translation>仅当误差越过 ± 该值时继电器才切换，单位为输出单位，以免噪声引起抖振；自动：噪声标准差的 3 倍</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Steady periods of the oscillation to average for Ku and Pu; the test stops by itself once that many agree (or after 60 s of relay)</source>
        <translation>用于平均求取 Ku 和 Pu 的稳态振荡周期数；一旦这么多个周期一致，试验即自动停止（或在继电器作用 60 s 后停止）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Copy the relay test&apos;s gains into Kp and Ki</source>
        <translation>将继电器试验得到的增益复制到 Kp 和 Ki</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No relay test yet.</source>
        <translation>尚未进行继电器试验。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Rule</source>
        <translation>整定规则</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Amplitude</source>
        <translation>幅值</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Hysteresis</source>
        <translation>滞环</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cycles</source>
        <translation>周期数</translation>
    </message>
    <message>
        <location line="+62"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the relay test; the plant is left safe</source>
        <translation>停止继电器试验；被控对象保持在安全状态</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Put a relay in the loop at this setpoint and limit: the plant oscillates at its ultimate period, which gives Ku, Pu and PI gains without a model</source>
        <translation>在此设定值和限幅下将继电器接入回路：被控对象以其临界周期振荡，由此无需模型即可得到 Ku、Pu 和 PI 增益</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>A relay test is going.</source>
        <translation>继电器试验正在进行。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A run is going; stop it first.</source>
        <translation>正在运行；请先停止。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Choose a plant first.</source>
        <translation>请先选择被控对象。</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Relay test on %1 at %2 %3...</source>
        <translation>正在 %1 上进行继电器试验（%2 %3）...</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>No relay result: %1</source>
        <translation>继电器试验无结果：%1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Relay test: %1</source>
        <translation>继电器试验：%1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Relay test: Ku %1 %2 per %3, Pu %4 s</source>
        <translation>继电器试验：Ku %1 %2 每 %3，Pu %4 s</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Ku = %1 %2 per %3, Pu = %4 s: %5 cycles of ±%6 %3.
Relay ±%7 %2 about u = %8 %2; K = %9 %3 per %2.
FOPDT τ = %10 s, θ = %11 s. %12: Kp %13, Ki %14.</source>
        <translation>Ku = %1 %2 每 %3，Pu = %4 s：%5 个幅值 ±%6 %3 的振荡周期。
继电器 ±%7 %2，围绕 u = %8 %2；K = %9 %3 每 %2。
一阶加纯滞后模型 τ = %10 s，θ = %11 s。%12：Kp %13，Ki %14。</translation>
    </message>
</context>
<context>
    <name>airmotor::ControlSchedulePanel</name>
    <message>
        <location filename="../app/docks/control_schedule_panel.cpp" line="+45"/>
        <source>Gain schedule</source>
        <translation>增益调度</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Add point</source>
        <translation>添加工作点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Remove point</source>
        <translation>移除工作点</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Load...</source>
        <translation>加载...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save...</source>
        <translation>保存...</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+358"/>
        <source>Tune schedule</source>
        <translation>整定调度表</translation>
    </message>
    <message>
        <location line="-353"/>
        <source>On: a run takes its gains (and actuator range) from this table, region by region, changed bumplessly as it goes. Off: the fixed Kp and Ki of the PI controller</source>
        <translation>开启：运行按区域从此表获取增益（及执行器范围），并在运行中无扰切换。关闭：使用 PI 控制器的固定 Kp 和 Ki</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>One operating point a row, in increasing &apos;At&apos;. Empty u min, u max: the run&apos;s limit; empty &apos;Up to&apos;: halfway to the next point</source>
        <translation>每行一个工作点，按“工作点”递增排列。u 下限、u 上限为空：取运行的限幅；“上界”为空：取到下一工作点的中点</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Add an operating point after the selected one</source>
        <translation>在所选工作点之后添加一个工作点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Remove the selected operating point</source>
        <translation>移除所选工作点</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Setpoint</source>
        <translation>设定值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Measurement</source>
        <translation>测量值</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>What picks the region: the setpoint (regions change with the steps) or the measured output (they follow the speed)</source>
        <translation>决定所处区域的变量：设定值（区域随阶跃切换）或测量输出（区域跟随转速）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Switched</source>
        <translation>切换</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Interpolated</source>
        <translation>插值</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Switched: the gains of the region the variable is in. Interpolated: linear between neighbouring points, held beyond the first and the last</source>
        <translation>切换：采用调度变量所在区域的增益。插值：在相邻工作点之间线性插值，在首、末工作点之外保持不变</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Switched: how far beyond a boundary the variable must go to leave a region, so that a noisy measurement at a boundary does not chatter between gains</source>
        <translation>切换：调度变量须越过边界多远才离开一个区域，以免边界处带噪声的测量值使增益来回抖动切换</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Read a gain schedule file (JSON, as airmotor tune-schedule writes)</source>
        <translation>读取增益调度文件（JSON，即 airmotor tune-schedule 写出的格式）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Write this schedule to a file airmotor control --schedule reads</source>
        <translation>将此调度表写入 airmotor control --schedule 可读取的文件</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>SIMC</source>
        <translation>SIMC</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ITAE</source>
        <translation>ITAE</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>How each region&apos;s PI is tuned: SIMC from a step test&apos;s FOPDT, or SIMC refined for the least ITAE of the step into the region from the one below (overshoot at most 10 %)</source>
        <translation>各区域 PI 的整定方式：SIMC 基于阶跃试验的一阶加纯滞后模型；或在 SIMC 基础上进一步优化，使从下方相邻区域阶跃进入该区域的 ITAE 最小（超调量不超过 10 %）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No schedule: load one, tune one or add points.</source>
        <translation>无调度表：请加载或整定一个调度表，或添加工作点。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>On</source>
        <translation>调度变量</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Hysteresis</source>
        <translation>滞环</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Tune</source>
        <translation>整定方法</translation>
    </message>
    <message>
        <location line="+40"/>
        <source>Name</source>
        <translation>名称</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>At</source>
        <translation>工作点</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Kp</source>
        <translation>Kp</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ki</source>
        <translation>Ki</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>u min</source>
        <translation>u 下限</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>u max</source>
        <translation>u 上限</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Up to</source>
        <translation>上界</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The region&apos;s name, shown on the plot and in the run&apos;s region column</source>
        <translation>区域名称，显示在图表和运行的区域列中</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The scheduling variable&apos;s value at the operating point, output units</source>
        <translation>调度变量在该工作点的取值，单位为输出单位</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The proportional gain there, input units per output unit</source>
        <translation>该处的比例增益，单位为输入单位/输出单位</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The integral gain there, input units per output unit and second</source>
        <translation>该处的积分增益，单位为输入单位/（输出单位·秒）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The region&apos;s lowest actuator command; empty: the run&apos;s limit</source>
        <translation>该区域执行器指令的下限；为空：取运行的限幅</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The region&apos;s highest actuator command; empty: the run&apos;s limit</source>
        <translation>该区域执行器指令的上限；为空：取运行的限幅</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Switched: the top of the region, where the next begins; empty: halfway to the next point</source>
        <translation>切换：区域的上界，即下一区域的起点；为空：取到下一工作点的中点</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Tune a PI at the simulator&apos;s low, medium and high operating points with this limit and anti-windup, as airmotor tune-schedule does, and fill the table</source>
        <translation>以此限幅和抗积分饱和设置，在仿真器的低、中、高工作点上整定 PI（与 airmotor tune-schedule 相同），并填入表格</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>Gain schedule: the table has no operating point; load, tune or add one.</source>
        <translation>增益调度：表中没有工作点；请加载、整定或添加一个。</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Gain schedule, row %1, %2: &apos;%3&apos; is not a number.</source>
        <translation>增益调度，第 %1 行，%2：“%3”不是数字。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Gain schedule, row %1, %2: a number is needed.</source>
        <translation>增益调度，第 %1 行，%2：需要填写数字。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Gain schedule: %1 (points[0] is the table&apos;s first row).</source>
        <translation>增益调度：%1（points[0] 为表格第一行）。</translation>
    </message>
    <message numerus="yes">
        <location line="+33"/>
        <source>Read %n operating point(s) from %1.</source>
        <translation>
            <numerusform>已从 %1 读取 %n 个工作点。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Warning: its operating points are in %1, the plant measures %2.</source>
        <translation>警告：其工作点以 %1 为单位，而被控对象的测量单位为 %2。</translation>
    </message>
    <message numerus="yes">
        <location line="+16"/>
        <source>Wrote %n operating point(s) to %1.</source>
        <translation>
            <numerusform>已将 %n 个工作点写入 %1。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Load gain schedule</source>
        <translation>加载增益调度表</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+7"/>
        <source>Gain schedules (*.json)</source>
        <translation>增益调度表 (*.json)</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Save gain schedule</source>
        <translation>保存增益调度表</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>A schedule is being tuned.</source>
        <translation>正在整定调度表。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Choose a plant first.</source>
        <translation>请先选择被控对象。</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Tuning %1 (%2 of %3) on %4...</source>
        <translation>正在 %4 上整定 %1（第 %2 个，共 %3 个）...</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>region %1: %2</source>
        <translation>区域 %1：%2</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the tuning; the table stays as it was</source>
        <translation>停止整定；表格保持原样</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tuning the low, medium and high regions by %1 on %2...</source>
        <translation>正在 %2 上用 %1 整定低、中、高三个区域...</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>No schedule tuned: %1</source>
        <translation>未能整定调度表：%1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>The tuned gains make no schedule: %1</source>
        <translation>整定所得增益无法构成调度表：%1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1 Kp %2, Ki %3</source>
        <translation>%1 Kp %2，Ki %3</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Tuned by %1 on %2: %3.</source>
        <translation>已用 %1 在 %2 上整定：%3。</translation>
    </message>
</context>
<context>
    <name>airmotor::ControlTuningPanel</name>
    <message>
        <location filename="../app/docks/control_tuning_panel.cpp" line="+18"/>
        <source>Tuning</source>
        <translation>整定</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+140"/>
        <source>Suggest gains</source>
        <translation>建议增益</translation>
    </message>
    <message>
        <location line="-138"/>
        <source>Apply</source>
        <translation>应用</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>SIMC</source>
        <translation>SIMC</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ITAE</source>
        <translation>ITAE</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SIMC: Skogestad&apos;s rule from a first-order-plus-dead-time fit of a step test. ITAE: SIMC refined in closed-loop simulations with this limit and anti-windup for the least ITAE, overshoot at most 10 %</source>
        <translation>SIMC：基于阶跃试验的一阶加纯滞后拟合的 Skogestad 整定规则。ITAE：在含该限幅和抗积分饱和的闭环仿真中对 SIMC 进一步优化，使 ITAE 最小，超调量不超过 10 %</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+126"/>
        <source>Suggest Kp and Ki for this plant, setpoint and limit</source>
        <translation>针对该被控对象、设定值和限幅建议 Kp 和 Ki</translation>
    </message>
    <message>
        <location line="-123"/>
        <source>No suggestion yet.</source>
        <translation>暂无建议。</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Copy the previewed gains into Kp and Ki</source>
        <translation>将预览中的增益复制到 Kp 和 Ki</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Robust (left) to fast (right): SIMC&apos;s closed-loop time constant τc from 8 θ to θ / 4. The middle is the suggestion itself. The preview follows; Apply applies what it shows</source>
        <translation>从鲁棒（左）到快速（右）：SIMC 的闭环时间常数 τc 从 8 θ 到 θ / 4。中间位置即建议本身。预览随之更新；“应用”应用预览所示的增益</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Response: robust to fast</source>
        <translation>响应：从鲁棒到快速</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Robust</source>
        <translation>鲁棒</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fast</source>
        <translation>快速</translation>
    </message>
    <message>
        <location line="+131"/>
        <location line="+63"/>
        <source>No preview: %1</source>
        <translation>无预览：%1</translation>
    </message>
    <message>
        <location line="-16"/>
        <source>Previewing Kp %1, Ki %2...</source>
        <translation>正在预览 Kp %1, Ki %2...</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>The suggestion: Kp %1, Ki %2.</source>
        <translation>建议：Kp %1, Ki %2。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SIMC with τc = %1 s (θ = %2 s): Kp %3, Ki %4.</source>
        <translation>SIMC，τc = %1 s（θ = %2 s）：Kp %3, Ki %4。</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Preview on %1: overshoot %2 %, settling %3.</source>
        <translation>在 %1 上的预览：超调 %2 %，调节时间 %3。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>none within the run</source>
        <translation>运行期间未稳定</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Gain margin %1, phase margin %2° (on the FOPDT).</source>
        <translation>增益裕度 %1，相位裕度 %2°（基于一阶加纯滞后模型）。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>infinite</source>
        <translation>无穷大</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>No margins: %1</source>
        <translation>无裕度：%1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the actuator sits at its limit and the output hardly moves: the limit lies below the plant&apos;s breakaway or inside its dead band</source>
        <translation>执行器停在限幅处而输出几乎不动：限幅低于对象的起动点或位于其死区内</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>small stability margins: the loop is close to oscillating</source>
        <translation>稳定裕度小：回路接近振荡</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>it does not settle within the run</source>
        <translation>运行期间未能稳定</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Warning: %1.</source>
        <translation>警告：%1。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Preview (not applied): Kp %1, Ki %2</source>
        <translation>预览（未应用）：Kp %1, Ki %2</translation>
    </message>
    <message>
        <location line="-205"/>
        <source>A suggestion is being worked out.</source>
        <translation>正在计算建议值。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Choose a plant first.</source>
        <translation>请先选择被控对象。</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the tuning</source>
        <translation>停止整定</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Working out %1 gains for %2 at %3 %4...</source>
        <translation>正在为 %2 计算 %1 增益（%3 %4）...</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>No suggestion: %1</source>
        <translation>无建议：%1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>FOPDT around u = %1 %2: K = %3 %4 per %2, τ = %5 s, θ = %6 s.
Suggested Kp %7, Ki %8 (ITAE %9, overshoot %10 %).</source>
        <translation>在 u = %1 %2 附近的一阶加纯滞后模型：K = %3 %4 每 %2，τ = %5 s，θ = %6 s。
建议 Kp %7，Ki %8（ITAE %9，超调量 %10 %）。</translation>
    </message>
</context>
<context>
    <name>airmotor::CorrelationPlot</name>
    <message>
        <location filename="../widgets/plot/validation_plots.cpp" line="+166"/>
        <source>Lag τ (samples)</source>
        <translation>滞后 τ（采样步）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Correlation (–)</source>
        <translation>相关系数（–）</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>95 % band ±%1</source>
        <translation>95 % 置信带 ±%1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>limit ±%1</source>
        <translation>界限 ±%1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>correlation</source>
        <translation>相关系数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>outside the band</source>
        <translation>超出置信带</translation>
    </message>
    <message numerus="yes">
        <location line="+24"/>
        <source>: %n lag(s) out</source>
        <translation>
            <numerusform>：%n 个滞后超出</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>airmotor::DataBoard</name>
    <message>
        <location filename="../app/docks/data_board.cpp" line="+39"/>
        <source>Data set</source>
        <translation>数据集</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Role</source>
        <translation>角色</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Samples</source>
        <translation>样本数</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ts (s)</source>
        <translation>Ts (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Length (s)</source>
        <translation>时长 (s)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Inputs</source>
        <translation>输入</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Outputs</source>
        <translation>输出</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edit a name to rename the data set</source>
        <translation>编辑名称以重命名数据集</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Estimation: the data set on display, which training and validation use (its first share estimates). Estimation, too: more runs the Training dock estimates on with it, each from its own initial conditions. Test: tested on instead of the rest of the estimation records</source>
        <translation>估计：当前显示的数据集，训练和验证使用它（其前一部分用于估计）。同时估计：训练面板与它一起估计的更多运行，每个都从自己的初始条件开始。测试：代替估计记录的其余部分用于测试</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>No data set yet: open one (File &gt; Open data) or record one (Acquisition).</source>
        <translation>尚无数据集：打开一个（文件 &gt; 打开数据）或录制一个（采集）。</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Double-click a row to show it; edit the name to rename it</source>
        <translation>双击一行以显示；编辑名称以重命名</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>An interrupted record: its samples up to the interruption</source>
        <translation>中断的记录：包含中断前的样本</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Estimation</source>
        <translation>估计</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Estimation, too</source>
        <translation>同时估计</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Test</source>
        <translation>测试</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Role of %1</source>
        <translation>%1 的角色</translation>
    </message>
</context>
<context>
    <name>airmotor::DisplayNames</name>
    <message>
        <location filename="../app/docks/display_names.cpp" line="+11"/>
        <source>Low-speed region of the study, 0-380 rev/min in reverse: PRBS between -850 and -650 counts, just above breakaway, where stick-slip and hysteresis make the plant most nonlinear.</source>
        <translation>研究中的低速区，反转 0-380 rev/min：PRBS 在 -850 与 -650 计数之间，略高于起动点，此处粘滑和迟滞使被控对象的非线性最强。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Medium-speed region, about 380-520 rev/min in reverse: -1100..-850 counts; the motor runs clear of static friction and the speed starts to saturate.</source>
        <translation>中速区，反转约 380-520 rev/min：-1100..-850 计数；马达已摆脱静摩擦，转速开始趋于饱和。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>High-speed region, about 520 rev/min up to the free speed (about 670 rev/min) in reverse: -2047..-1100 counts; the flow through the exhaust limits the speed.</source>
        <translation>高速区，反转约 520 rev/min 至空载转速（约 670 rev/min）：-2047..-1100 计数；排气流量限制了转速。</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>clamp</source>
        <translation>钳位</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>back-calculation</source>
        <translation>反算法</translation>
    </message>
</context>
<context>
    <name>airmotor::ExcitationDesigner</name>
    <message>
        <location filename="../widgets/excitation/excitation_designer.cpp" line="+63"/>
        <source>Custom</source>
        <translation>自定义</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Study: PRBS -850 to -650 counts, Ts 55 ms</source>
        <translation>研究：PRBS -850 至 -650 计数，Ts 55 ms</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Study: random steps -5 to 5, hold 1-5 s</source>
        <translation>研究：随机阶跃 -5 至 5，保持 1-5 s</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+3"/>
        <location line="+1"/>
        <location line="+1"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+1"/>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Save as CSV...</source>
        <translation>另存为 CSV...</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>PRBS (maximum-length LFSR)</source>
        <translation>PRBS（最大长度 LFSR）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Multi-level PRBS (maximum-length, GF(q))</source>
        <translation>多电平 PRBS（最大长度，GF(q)）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Random steps (APRBS)</source>
        <translation>随机阶跃（APRBS）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Step</source>
        <translation>阶跃</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Multisine, random phases</source>
        <translation>多正弦，随机相位</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+1"/>
        <location line="+1"/>
        <source>auto</source>
        <translation>自动</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time of the step after the first sample</source>
        <translation>阶跃相对于第一个样本的时刻</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Start from one of the study&apos;s excitations, or a custom signal</source>
        <translation>从研究中的某个激励信号或自定义信号开始</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The kind of excitation signal</source>
        <translation>激励信号的类型</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Length of the signal, in samples</source>
        <translation>信号长度，单位为样本数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sample time, in seconds</source>
        <translation>采样时间，单位为秒</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Lowest level of the signal, in its unit</source>
        <translation>信号的最低电平，采用其自身单位</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Highest level of the signal, in its unit</source>
        <translation>信号的最高电平，采用其自身单位</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Random steps: shortest time a level is held, in seconds</source>
        <translation>随机阶跃：电平保持的最短时间，单位为秒</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Random steps: longest time a level is held, in seconds</source>
        <translation>随机阶跃：电平保持的最长时间，单位为秒</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>PRBS: length of the shift register in bits (period 2^n - 1); auto fits the samples</source>
        <translation>PRBS：移位寄存器长度（位），周期为 2^n - 1；“自动”按样本数确定</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PRBS: samples each bit (multi-level: each level) is held</source>
        <translation>PRBS：每一位（多电平：每个电平）保持的样本数</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Multi-level PRBS: equally spaced levels from low to high, each visited equally often, so that a nonlinear model sees the amplitudes between the two of a PRBS</source>
        <translation>多电平 PRBS：从低到高等间距的电平，每个电平出现次数相同，使非线性模型能看到 PRBS 两个电平之间的幅值</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Multisine: lowest frequency, in Hz</source>
        <translation>多正弦：最低频率，单位为 Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Multisine: highest frequency, in Hz</source>
        <translation>多正弦：最高频率，单位为 Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Seeds the random levels, holds or phases</source>
        <translation>随机电平、保持时间或相位的种子</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Unit of the signal (e.g. V or counts), written to the CSV header</source>
        <translation>信号的单位（如 V 或 counts），写入 CSV 文件头</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save the signal as a CSV file (time and u)</source>
        <translation>将信号保存为 CSV 文件（时间和 u）</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Preset</source>
        <translation>预设</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Signal</source>
        <translation>信号</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Samples</source>
        <translation>样本数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sample time</source>
        <translation>采样时间</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Low / minimum</source>
        <translation>低电平 / 最小值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>High / maximum</source>
        <translation>高电平 / 最大值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Shortest hold</source>
        <translation>最短保持时间</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Longest hold</source>
        <translation>最长保持时间</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Step time</source>
        <translation>阶跃时刻</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Register length</source>
        <translation>寄存器长度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Samples per bit</source>
        <translation>每位样本数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Levels</source>
        <translation>电平数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Lowest frequency</source>
        <translation>最低频率</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Highest frequency</source>
        <translation>最高频率</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Seed</source>
        <translation>随机种子</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Unit</source>
        <translation>单位</translation>
    </message>
    <message>
        <location line="+106"/>
        <source>Cannot generate: %1</source>
        <translation>无法生成：%1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 samples, %2 s</source>
        <translation>%1 个样本，%2 s</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>; %1 levels, register of %2, period %3 samples (%4 s)</source>
        <translation>；%1 个电平，寄存器长度 %2，周期 %3 个样本（%4 s）</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>; %1-bit register, period %2 samples (%3 s)</source>
        <translation>；%1 位寄存器，周期 %2 个样本（%3 s）</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>There is no valid signal to save.</source>
        <translation>没有可保存的有效信号。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Save excitation</source>
        <translation>保存激励信号</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV 文件 (*.csv)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save failed</source>
        <translation>保存失败</translation>
    </message>
</context>
<context>
    <name>airmotor::ExerciseDock</name>
    <message>
        <location filename="../app/docks/exercise_dock.cpp" line="+18"/>
        <location line="+105"/>
        <source>No exercise: File &gt; Open exercise...</source>
        <translation>没有练习：文件 &gt; 打开练习...</translation>
    </message>
    <message>
        <location line="-95"/>
        <source>Task</source>
        <translation>任务</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Points</source>
        <translation>分数</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Result</source>
        <translation>结果</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Student %1; your plant: %2</source>
        <translation>学生 %1；你的对象：%2</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Check</source>
        <translation>检查</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Answer...</source>
        <translation>作答...</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>last checked %1: %2</source>
        <translation>上次检查 %1：%2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>passed</source>
        <translation>通过</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>not passed</source>
        <translation>未通过</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not checked yet</source>
        <translation>尚未检查</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Press Check beside a task to see how you are doing.</source>
        <translation>点击任务旁的“检查”查看进展。</translation>
    </message>
    <message>
        <location line="+49"/>
        <source>Open an exercise first (File &gt; Open exercise...).</source>
        <translation>请先打开一个练习（文件 &gt; 打开练习...）。</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>A check is running.</source>
        <translation>正在检查。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Checking &quot;%1&quot;...</source>
        <translation>正在检查“%1”...</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>The check could not run: %1</source>
        <translation>无法运行检查：%1</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Passed: %1</source>
        <translation>通过：%1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Not yet: %1</source>
        <translation>尚未通过：%1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1 (target %2)</source>
        <translation>%1（目标 %2）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nothing to measure yet</source>
        <translation>尚无可测量的内容</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PASS, %1 points: %2</source>
        <translation>通过，%1 分：%2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>FAIL: %1</source>
        <translation>未通过：%1</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Points so far: %1 of %2</source>
        <translation>目前得分：%1 / %2</translation>
    </message>
</context>
<context>
    <name>airmotor::HardwarePanel</name>
    <message>
        <location filename="../app/docks/hardware_panel.cpp" line="+137"/>
        <source>Browse...</source>
        <translation>浏览...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Edit profile...</source>
        <translation>编辑配置...</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+218"/>
        <source>Connect</source>
        <translation>连接</translation>
    </message>
    <message>
        <location line="-205"/>
        <source>The rig&apos;s backend: modbus-tcp://HOST:PORT[?unit=N], modbus-rtu:///dev/ttyUSB0?baud=19200&amp;unit=1 or firmata:///dev/ttyACM0?baud=57600. The virtual rig (airmotor-rig --modbus-tcp 127.0.0.1:1502) serves the simulator.</source>
        <translation>试验台后端：modbus-tcp://HOST:PORT[?unit=N]、modbus-rtu:///dev/ttyUSB0?baud=19200&amp;unit=1 或 firmata:///dev/ttyACM0?baud=57600。虚拟试验台（airmotor-rig --modbus-tcp 127.0.0.1:1502）提供仿真器服务。</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+49"/>
        <source>default for the URI&apos;s scheme</source>
        <translation>URI 方案的默认值</translation>
    </message>
    <message>
        <location line="-47"/>
        <source>A rig profile (JSON: channels, scaling, limits, safe value, sample time); empty takes the virtual rig&apos;s profile for the URI&apos;s scheme</source>
        <translation>试验台配置文件（JSON：通道、缩放、限值、安全值、采样时间）；留空则使用该 URI 方案对应的虚拟试验台配置</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Choose a rig profile file</source>
        <translation>选择试验台配置文件</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Edit the rig profile (channels, scaling, limits, safe value, valves, registers or pins); the edited profile is used for the next Connect and run</source>
        <translation>编辑试验台配置（通道、标定、限幅、安全值、阀门、寄存器或引脚）；编辑后的配置用于下一次连接和运行</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Check the connection: connect, take one reading and disconnect, off the GUI thread</source>
        <translation>检查连接：在 GUI 线程之外连接、读取一次并断开</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Samples read, samples dropped (read but not recorded), overruns (work past the next deadline), backend timeouts and retries, and the request latency</source>
        <translation>已读样本、丢弃样本（已读取但未记录）、超时运行（工作超过下一个时限）、后端超时与重试次数，以及请求延迟</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>URI</source>
        <translation>URI</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+79"/>
        <source>Rig profile</source>
        <translation>试验台配置</translation>
    </message>
    <message>
        <location line="-19"/>
        <source>edited profile &apos;%1&apos;, not saved</source>
        <translation>已编辑的配置“%1”，未保存</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Rig profiles (*.json)</source>
        <translation>试验台配置文件 (*.json)</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>connecting to %1...</source>
        <translation>正在连接 %1...</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>%1 %2 at %3</source>
        <translation>%1 %2，位于 %3</translation>
    </message>
    <message>
        <location line="+17"/>
        <location line="+29"/>
        <source>disconnected</source>
        <translation>已断开</translation>
    </message>
    <message>
        <location line="-25"/>
        <location line="+27"/>
        <source>connecting…</source>
        <translation>正在连接…</translation>
    </message>
    <message>
        <location line="-23"/>
        <location line="+25"/>
        <source>connected</source>
        <translation>已连接</translation>
    </message>
    <message>
        <location line="-21"/>
        <location line="+24"/>
        <source>error</source>
        <translation>错误</translation>
    </message>
    <message>
        <location line="-16"/>
        <source>Disconnect</source>
        <translation>断开</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>rig profile &apos;%1&apos;: %2</source>
        <translation>试验台配置“%1”：%2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&apos;%1&apos; is not a backend URI</source>
        <translation>“%1”不是后端 URI</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>samples %1 · dropped %2 · overruns %3 · timeouts %4 · retries %5 · latency %6 ms (max %7 ms)</source>
        <translation>样本 %1 · 丢弃 %2 · 超时运行 %3 · 超时 %4 · 重试 %5 · 延迟 %6 ms（最大 %7 ms）</translation>
    </message>
</context>
<context>
    <name>airmotor::HorizonPlot</name>
    <message>
        <location filename="../widgets/plot/validation_plots.cpp" line="+29"/>
        <source>Prediction horizon (samples ahead)</source>
        <translation>预测步长（超前采样数）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit (%)</source>
        <translation>拟合度 (%)</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>free run</source>
        <translation>自由运行</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Reset view</source>
        <translation>重置视图</translation>
    </message>
</context>
<context>
    <name>airmotor::MainWindow</name>
    <message>
        <location filename="../app/workbench/main_window.cpp" line="+70"/>
        <source>Acquisition</source>
        <translation>数据采集</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Run an excitation on the simulated air motor or a rig and record u and y.</source>
        <translation>在仿真气动马达或试验台上施加激励信号并记录 u 和 y。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Training</source>
        <translation>训练</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit NARX MLP, Elman and ARX models to the data and watch training live.</source>
        <translation>用数据拟合 NARX MLP、Elman 和 ARX 模型，并实时观察训练过程。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Validation</source>
        <translation>验证</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>One-step-ahead and free-run prediction, error metrics, correlation tests.</source>
        <translation>一步预测与自由运行预测、误差指标、相关性检验。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>ANFIS</source>
        <translation>ANFIS</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>First-order TSK ANFIS models and a membership-function editor.</source>
        <translation>一阶 TSK ANFIS 模型及隶属函数编辑器。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Control</source>
        <translation>控制</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PI control with saturation and anti-windup around a plant or a model.</source>
        <translation>针对被控对象或模型的带限幅和抗积分饱和的 PI 控制。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Data sets</source>
        <translation>数据集</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The project&apos;s data sets: their length, sample time and channels, which one estimates and which one tests; rename one by editing its name.</source>
        <translation>项目的数据集：时长、采样时间和通道，哪个用于估计、哪个用于测试；编辑名称即可重命名。</translation>
    </message>
    <message>
        <location filename="../app/workbench/main_window_data.cpp" line="+2"/>
        <source>%1 samples, Ts %2 s, %3 s long; inputs: %4; outputs: %5</source>
        <translation>%1 个样本，Ts %2 s，时长 %3 s；输入：%4；输出：%5</translation>
    </message>
    <message>
        <location filename="../app/workbench/main_window.cpp" line="+16"/>
        <source>Air Motor Workbench</source>
        <translation>气动马达工作台</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&lt;h2&gt;Air Motor Workbench&lt;/h2&gt;&lt;p&gt;Open a data set with &lt;b&gt;File &amp;gt; Open data&lt;/b&gt; (CSV), or design an excitation with &lt;b&gt;Tools &amp;gt; Excitation designer&lt;/b&gt;.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;气动马达工作台&lt;/h2&gt;&lt;p&gt;通过&lt;b&gt;文件 &amp;gt; 打开数据&lt;/b&gt;（CSV）打开数据集，或通过&lt;b&gt;工具 &amp;gt; 激励信号设计器&lt;/b&gt;设计激励信号。&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+10"/>
        <location filename="../app/workbench/main_window_data.cpp" line="+252"/>
        <source>No data set</source>
        <translation>无数据集</translation>
    </message>
    <message>
        <location line="+78"/>
        <source>Acquisition (running)</source>
        <translation>数据采集（进行中）</translation>
    </message>
    <message>
        <location line="+112"/>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Open &amp;data (CSV, MAT)...</source>
        <translation>打开数据(&amp;D)（CSV、MAT）...</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ctrl+Shift+O</source>
        <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save data as &amp;CSV or MAT...</source>
        <translation>将数据保存为 &amp;CSV 或 MAT...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Write the data set on display as CSV or as a MATLAB .mat file</source>
        <translation>将当前显示的数据集写为 CSV 或 MATLAB .mat 文件</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&amp;Reset layout</source>
        <translation>重置布局(&amp;R)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Every dock back in its first place, and the window fitted to the screen</source>
        <translation>所有停靠窗口回到初始位置，窗口适应屏幕</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Presentation mode</source>
        <translation>演示模式(&amp;P)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ctrl+Shift+P</source>
        <translation>Ctrl+Shift+P</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Larger type and wider plot lines, for a projector and the back row</source>
        <translation>更大的字体和更粗的曲线，适合投影仪和后排观众</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Data plot</source>
        <translation>数据图(&amp;D)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Validation results</source>
        <translation>验证结果(&amp;V)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;ANFIS editor</source>
        <translation>ANFIS 编辑器(&amp;A)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>C&amp;ontrol runs</source>
        <translation>控制运行(&amp;O)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Show it in the centre of the window</source>
        <translation>在窗口中央显示</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Set up the s&amp;tudy</source>
        <translation>设置研究(&amp;T)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The settings airmotor paper uses, in every dock: the record, the three models&apos; training and the PI test on the ANFIS model</source>
        <translation>将 airmotor paper 使用的设置放入每个停靠窗口：记录、三个模型的训练以及在 ANFIS 模型上的 PI 试验</translation>
    </message>
    <message>
        <location filename="../app/workbench/main_window_data.cpp" line="-86"/>
        <source>%1 estimates; choose another data set to test on.</source>
        <translation>%1 用于估计；请选择另一个数据集进行测试。</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>There is no data set %1.</source>
        <translation>没有数据集 %1。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A data set needs a name.</source>
        <translation>数据集需要一个名称。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>There is already a data set %1.</source>
        <translation>已存在数据集 %1。</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>Renamed %1 to %2.</source>
        <translation>已将 %1 重命名为 %2。</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>CSV data (*.csv);;MATLAB data (*.mat)</source>
        <translation>CSV 数据 (*.csv);;MATLAB 数据 (*.mat)</translation>
    </message>
    <message>
        <location filename="../app/workbench/main_window.cpp" line="+111"/>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message>
        <location line="-148"/>
        <source>&amp;Export plot</source>
        <translation>导出图表(&amp;E)</translation>
    </message>
    <message>
        <location line="-225"/>
        <location filename="../app/workbench/main_window_exercise.cpp" line="+86"/>
        <source>Exercise</source>
        <translation>练习</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>A lab exercise: its text, its tasks and a check for each, on your own motor (File &gt; Open exercise...).</source>
        <translation>实验练习：说明、任务及每项任务的检查，在你自己的电机上进行（文件 &gt; 打开练习...）。</translation>
    </message>
    <message>
        <location line="+227"/>
        <source>As %1...</source>
        <translation>导出为 %1...</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>&amp;Tools</source>
        <translation>工具(&amp;T)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Excitation designer...</source>
        <translation>激励信号设计器(&amp;E)...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Static map of the air motor...</source>
        <translation>气动马达静态特性(&amp;S)...</translation>
    </message>
    <message>
        <location filename="../app/workbench/main_window_data.cpp" line="-217"/>
        <source>Open data</source>
        <translation>打开数据</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Data (*.csv *.txt *.mat);;All files (*)</source>
        <translation>数据 (*.csv *.txt *.mat);;所有文件 (*)</translation>
    </message>
    <message>
        <location line="+10"/>
        <location line="+23"/>
        <source>Cannot open data</source>
        <translation>无法打开数据</translation>
    </message>
    <message>
        <location line="-12"/>
        <location filename="../app/workbench/main_window_project.cpp" line="+183"/>
        <source>Reading %1...</source>
        <translation>正在读取 %1...</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Could not read %1</source>
        <translation>无法读取 %1</translation>
    </message>
    <message>
        <location line="+184"/>
        <source>Save data</source>
        <translation>保存数据</translation>
    </message>
    <message>
        <location line="+7"/>
        <location filename="../app/workbench/main_window_project.cpp" line="+246"/>
        <source>Save failed</source>
        <translation>保存失败</translation>
    </message>
    <message>
        <location line="+3"/>
        <location filename="../app/workbench/main_window_project.cpp" line="+8"/>
        <source>Saved %1</source>
        <translation>已保存 %1</translation>
    </message>
    <message>
        <location filename="../app/workbench/main_window.cpp" line="+76"/>
        <source>Excitation designer</source>
        <translation>激励信号设计器</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Export plot</source>
        <translation>导出图表</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Open a data set first.</source>
        <translation>请先打开一个数据集。</translation>
    </message>
    <message>
        <location filename="../app/workbench/main_window_project.cpp" line="-392"/>
        <source>Air Motor Workbench projects (*.airmotor)</source>
        <translation>气动马达工作台项目 (*.airmotor)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>untitled</source>
        <translation>未命名</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;New project</source>
        <translation>新建项目(&amp;N)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>New project</source>
        <translation>新建项目</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Open project...</source>
        <translation>打开项目(&amp;O)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open &amp;recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Save project</source>
        <translation>保存项目(&amp;S)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Save project &amp;as...</source>
        <translation>项目另存为(&amp;A)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Open e&amp;xercise...</source>
        <translation>打开练习(&amp;X)...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Exercises (*.json)</source>
        <translation>练习 (*.json)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Your student ID:</source>
        <translation>你的学号：</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Export &amp;report (PDF, HTML)...</source>
        <translation>导出报告(&amp;R)（PDF、HTML）...</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ctrl+Shift+E</source>
        <translation>Ctrl+Shift+E</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Export report</source>
        <translation>导出报告</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>%1 - Air Motor Workbench</source>
        <translation>%1 - 气动马达工作台</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Open project</source>
        <translation>打开项目</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Project in use</source>
        <translation>项目正在使用中</translation>
    </message>
    <message>
        <location line="+11"/>
        <location line="+118"/>
        <source>open it</source>
        <translation>打开它</translation>
    </message>
    <message>
        <location line="-108"/>
        <source>Salvaging %1...</source>
        <translation>正在抢救 %1...</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Could not salvage %1</source>
        <translation>无法抢救 %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cannot salvage project</source>
        <translation>无法抢救项目</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Salvaged project</source>
        <translation>已抢救的项目</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 holds what could be read of %2. Not recovered:

%3</source>
        <translation>%1 包含从 %2 中能读取的内容。未能恢复：

%3</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Could not open %1</source>
        <translation>无法打开 %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cannot open project</source>
        <translation>无法打开项目</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Salvage...</source>
        <translation>抢救...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save what this project still holds as a new project and open it</source>
        <translation>将此项目中仍可读取的内容另存为新项目并打开</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Save the salvaged project as</source>
        <translation>将抢救的项目另存为</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> (salvaged).airmotor</source>
        <translation>（已抢救）.airmotor</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Air Motor projects (*.airmotor)</source>
        <translation>Air Motor 项目 (*.airmotor)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1 (%2 samples)</source>
        <translation>%1（%2 个样本）</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Interrupted records</source>
        <translation>中断的记录</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>These records were cut short (the workbench or the command that recorded them stopped before they finished):

%1

Keep the samples they have?</source>
        <translation>这些记录被提前中断（工作台或记录命令在完成前停止）：

%1

保留其中已有的样本吗？</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Opened %1</source>
        <translation>已打开 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Opened %1; not restored: %2</source>
        <translation>已打开 %1；未恢复：%2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Parts of the project left out</source>
        <translation>项目的部分内容已略去</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>These parts of %1 could not be read and are left out; the rest of the project is open. Saving the project writes it without them.

%2</source>
        <translation>%1 中的以下部分无法读取，已略去；项目的其余部分已打开。保存项目时，文件中将不再包含它们。

%2</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Save project</source>
        <translation>保存项目</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Save the changes to %1?</source>
        <translation>保存对 %1 的更改吗？</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Discarded changes cannot be recovered.</source>
        <translation>放弃的更改无法恢复。</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>%1: a save is already in progress</source>
        <translation>%1：保存已在进行中</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1: an acquisition is recording into %2; save when it has finished</source>
        <translation>%1：正在采集并记录到 %2；请在其结束后保存</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: a control run is recording into %2; save when it has finished</source>
        <translation>%1：控制运行正在记录到 %2；请在其结束后保存</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>save over it</source>
        <translation>覆盖保存</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Saving %1...</source>
        <translation>正在保存 %1...</translation>
    </message>
    <message>
        <location line="+69"/>
        <source>%1: a report is already being written</source>
        <translation>%1：报告正在写入中</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Writing the report %1...</source>
        <translation>正在写入报告 %1...</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Report not written</source>
        <translation>报告未写入</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Wrote the report %1 (and its HTML version)</source>
        <translation>已写入报告 %1（及其 HTML 版本）</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Recover work</source>
        <translation>恢复工作</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>There is unsaved work from %1 (the workbench was closed without saving, or stopped unexpectedly). Restore it?</source>
        <translation>存在 %1 的未保存工作（工作台未保存即关闭，或意外终止）。是否恢复？</translation>
    </message>
    <message>
        <location line="+56"/>
        <source>Recover records</source>
        <translation>恢复记录</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>These records were acquired in an untitled project after its last save, and the workbench stopped before it could keep them. Their files are still on disk:

%1

Open them as data sets?</source>
        <translation>这些记录是在未命名项目上次保存之后采集的，而工作台在保留它们之前就已停止。它们的文件仍在磁盘上：

%1

要将它们作为数据集打开吗？</translation>
    </message>
    <message numerus="yes">
        <location line="+8"/>
        <source>Reading %n record(s)...</source>
        <translation>
            <numerusform>正在读取 %n 条记录...</numerusform>
        </translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Cannot open records</source>
        <translation>无法打开记录</translation>
    </message>
    <message>
        <location filename="../app/workbench/workbench_menus.cpp" line="+30"/>
        <source>&amp;Run</source>
        <translation>运行(&amp;R)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Start &amp;acquisition</source>
        <translation>开始采集(&amp;A)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ctrl+R</source>
        <translation>Ctrl+R</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Stop a&amp;cquisition</source>
        <translation>停止采集(&amp;C)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ctrl+Shift+R</source>
        <translation>Ctrl+Shift+R</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Train model</source>
        <translation>训练模型(&amp;T)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ctrl+T</source>
        <translation>Ctrl+T</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Ca&amp;ncel training</source>
        <translation>取消训练(&amp;N)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ctrl+Shift+T</source>
        <translation>Ctrl+Shift+T</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Validate models</source>
        <translation>验证模型(&amp;V)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Ctrl+Shift+V</source>
        <translation>Ctrl+Shift+V</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Start &amp;control run</source>
        <translation>开始控制运行(&amp;C)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>F5</source>
        <translation>F5</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>St&amp;op control run</source>
        <translation>停止控制运行(&amp;O)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Shift+F5</source>
        <translation>Shift+F5</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Stop &amp;everything</source>
        <translation>全部停止(&amp;E)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Stop the acquisition, the control run and the training (Esc)</source>
        <translation>停止采集、控制运行和训练 (Esc)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Se&amp;ttings...</source>
        <translation>设置(&amp;T)...</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;User guide</source>
        <translation>用户指南(&amp;U)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;About</source>
        <translation>关于(&amp;A)</translation>
    </message>
    <message>
        <location filename="../app/workbench/main_window_study.cpp" line="+37"/>
        <source>The study is set up (seed %1, as airmotor paper --seed %1): Start the acquisition; train the NARX MLP, then Study &gt; Elman network and Study &gt; ANFIS in the Training dock; validate; run the PI on the ANFIS model without and with anti-windup.</source>
        <translation>研究已设置（种子 %1，与 airmotor paper --seed %1 相同）：开始采集；训练 NARX MLP，然后在训练停靠窗口中选择 研究 &gt; Elman 网络 和 研究 &gt; ANFIS；验证；在 ANFIS 模型上分别不带和带抗饱和运行 PI。</translation>
    </message>
    <message>
        <location filename="../app/workbench/main_window_exercise.cpp" line="-63"/>
        <location filename="../app/workbench/main_window_project.cpp" line="-516"/>
        <location line="+4"/>
        <source>Open exercise</source>
        <translation>打开练习</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>An exercise needs your student ID.</source>
        <translation>练习需要你的学号。</translation>
    </message>
    <message>
        <location line="+66"/>
        <source>Your motor (%1)</source>
        <translation>你的电机（%1）</translation>
    </message>
</context>
<context>
    <name>airmotor::MembershipEditor</name>
    <message>
        <location filename="../widgets/anfis/membership_editor.cpp" line="+68"/>
        <source>Membership (–)</source>
        <translation>隶属度（–）</translation>
    </message>
</context>
<context>
    <name>airmotor::OverlayPlot</name>
    <message>
        <location filename="../widgets/plot/validation_plots.cpp" line="-285"/>
        <source>Time (s)</source>
        <translation>时间 (s)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>estimation | test</source>
        <translation>辨识 | 测试</translation>
    </message>
    <message>
        <location line="+63"/>
        <source>Reset view</source>
        <translation>重置视图</translation>
    </message>
</context>
<context>
    <name>airmotor::SettingsDialog</name>
    <message>
        <location filename="../app/workbench/settings_dialog.cpp" line="+14"/>
        <source>Settings</source>
        <translation>设置</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>System</source>
        <translation>跟随系统</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The language of menus, docks and dialogs; System follows the desktop&apos;s locale</source>
        <translation>菜单、面板和对话框的语言；“跟随系统”使用桌面的区域设置</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The language applies the next time the workbench starts.</source>
        <translation>语言将在工作台下次启动时生效。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
</context>
<context>
    <name>airmotor::StaticMapPlot</name>
    <message>
        <location filename="../widgets/plot/static_map_plot.cpp" line="+46"/>
        <location line="+26"/>
        <location line="+50"/>
        <source>Command increasing</source>
        <translation>指令递增</translation>
    </message>
    <message>
        <location line="-75"/>
        <location line="+26"/>
        <location line="+50"/>
        <source>Command decreasing</source>
        <translation>指令递减</translation>
    </message>
</context>
<context>
    <name>airmotor::StepMetricsTable</name>
    <message>
        <location filename="../widgets/plot/step_metrics_table.cpp" line="+63"/>
        <source>Step metrics of every run, measured from y(0) to the final setpoint</source>
        <translation>每次运行的阶跃指标，从 y(0) 到最终设定值测量</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>y&apos;s unit</source>
        <translation>y 的单位</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>u&apos;s unit</source>
        <translation>u 的单位</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Run</source>
        <translation>运行</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Plant</source>
        <translation>被控对象</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Kp</source>
        <translation>Kp</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ki</source>
        <translation>Ki</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Anti-windup</source>
        <translation>抗积分饱和</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Limits (%1)</source>
        <translation>限幅 (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Setpoint (%1)</source>
        <translation>设定值 (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Overshoot (%)</source>
        <translation>超调量 (%)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rise time (s)</source>
        <translation>上升时间 (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Settling time (s)</source>
        <translation>调节时间 (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Peak time (s)</source>
        <translation>峰值时间 (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Steady-state error (%1)</source>
        <translation>稳态误差 (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>IAE (%1·s)</source>
        <translation>IAE (%1·s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ISE ((%1)²·s)</source>
        <translation>ISE ((%1)²·s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ITAE (%1·s²)</source>
        <translation>ITAE (%1·s²)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>max |u| (%1)</source>
        <translation>max |u| (%1)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Saturated (s)</source>
        <translation>饱和时间 (s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Warning</source>
        <translation>警告</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>End</source>
        <translation>结束</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Within 2 % of the step for good; — when it never settled</source>
        <translation>最终保持在阶跃幅值的 2 % 以内；从未稳定时显示 —</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Time during which the limit stage changed u</source>
        <translation>限幅环节改变 u 的时间</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A run that never moved, or one that did not settle but oscillates</source>
        <translation>从未动作的运行，或未稳定而持续振荡的运行</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>%</source>
        <translation>%</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+1"/>
        <location line="+1"/>
        <location line="+6"/>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>·s</source>
        <translation>·s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>·s²</source>
        <translation>·s²</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>never reached 10 % of the step (at most %1 %)</source>
        <translation>从未达到阶跃的 10 %（最多 %1 %）</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>sustained oscillation of ±%1 %2, period %3 s</source>
        <translation>持续振荡 ±%1 %2，周期 %3 s</translation>
    </message>
</context>
<context>
    <name>airmotor::StepResponsePlot</name>
    <message>
        <location filename="../widgets/plot/step_response_plot.cpp" line="+166"/>
        <source>Time (s)</source>
        <translation>时间 (s)</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>Speed (%1)</source>
        <translation>转速 (%1)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Output %1</source>
        <translation>输出 %1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Output %1 (%2)</source>
        <translation>输出 %1 (%2)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Control signal %1</source>
        <translation>控制量 %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Control signal (%1)</source>
        <translation>控制量 (%1)</translation>
    </message>
    <message>
        <location line="+27"/>
        <location line="+155"/>
        <source>Setpoint, %1</source>
        <translation>设定值，%1</translation>
    </message>
    <message>
        <location line="-151"/>
        <source>Before the limit, %1</source>
        <translation>限幅前，%1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Applied u, %1</source>
        <translation>实际施加的 u，%1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Limit %1, %2</source>
        <translation>限幅 %1，%2</translation>
    </message>
    <message>
        <location line="+309"/>
        <source>Setpoint r (dashed)</source>
        <translation>设定值 r（虚线）</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Region %1 (shaded)</source>
        <translation>区域 %1（阴影）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Applied u</source>
        <translation>实际施加的 u</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Controller output before the limit (dotted)</source>
        <translation>限幅前的控制器输出（点线）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Limits (dash-dot)</source>
        <translation>限幅（点划线）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Saturated (shaded)</source>
        <translation>饱和（阴影）</translation>
    </message>
    <message>
        <location line="+85"/>
        <source>Step response</source>
        <translation>阶跃响应</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Reset view</source>
        <translation>重置视图</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show the controller output before the limit</source>
        <translation>显示限幅前的控制器输出</translation>
    </message>
</context>
<context>
    <name>airmotor::StructureSearchDialog</name>
    <message>
        <location filename="../app/docks/structure_search_dialog.cpp" line="+27"/>
        <source>Search</source>
        <translation>搜索</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+297"/>
        <source>Add selected (★) to models</source>
        <translation>将选中项（★）加入模型</translation>
    </message>
    <message>
        <location line="-296"/>
        <source>Search structure</source>
        <translation>结构搜索</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Stop the search after the fits running; the candidates so far are kept</source>
        <translation>在正在进行的拟合结束后停止搜索；保留已完成的候选结构</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Add the search&apos;s model to the Training dock&apos;s models, with its OSA MSE on the test part: the selected candidate (★, the least free-run MSE over the estimation part), or for an MLP the mean of it and the next best (+)</source>
        <translation>将搜索得到的模型加入训练停靠窗的模型列表，并给出其在测试部分的 OSA MSE：选中的候选结构（★，估计部分自由运行 MSE 最小者），或对 MLP 为它与其后几个最佳者（+）的平均</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%v of %m</source>
        <translation>%v / %m</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>From the Training dock</source>
        <translation>来自训练面板</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Model</source>
        <translation>模型</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Hold-out share</source>
        <translation>留出比例</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Data</source>
        <translation>数据</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Algorithm, epochs, restarts, seed and the rest: the Training dock&apos;s.</source>
        <translation>算法、训练轮数、重启次数、随机种子及其余设置：同训练面板。</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Close the dialog; a running search is cancelled</source>
        <translation>关闭对话框；正在进行的搜索将被取消</translation>
    </message>
    <message numerus="yes">
        <location line="+75"/>
        <source>%1 and %n more data set(s)</source>
        <translation>
            <numerusform>%1 及另外 %n 个数据集</numerusform>
        </translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: %2 estimation samples (the test part&apos;s %3 are not used)</source>
        <translation>%1：辨识部分 %2 个样本（测试部分的 %3 个样本不参与）</translation>
    </message>
    <message>
        <location line="+138"/>
        <source>%1; best so far (★): %2, MPO MSE %3</source>
        <translation>%1；目前最佳（★）：%2，MPO MSE %3</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>Add the mean (★, +) to models</source>
        <translation>将平均模型（★、+）加入模型</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>ny%1 nu%2 nk%3</source>
        <translation>ny%1 nu%2 nk%3</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>search: %1 mean of %2 %3</source>
        <translation>搜索：%1 %2 个的平均 %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>search: %1 %2 h%3</source>
        <translation>搜索：%1 %2 h%3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>search: %1 %2</source>
        <translation>搜索：%1 %2</translation>
    </message>
    <message numerus="yes">
        <location line="-193"/>
        <source>%n candidate(s)</source>
        <translation>
            <numerusform>%n 个候选结构</numerusform>
        </translation>
    </message>
    <message>
        <location line="-121"/>
        <source>Fit every candidate on the estimation part with the Training dock&apos;s settings, side by side on the cores, and select the least free-run MSE over the estimation part</source>
        <translation>用训练面板的设置在辨识部分上拟合每个候选（多核并行），并选出整个辨识部分上自由运行 MSE 最小者</translation>
    </message>
    <message>
        <location line="+98"/>
        <source>%1 of the estimation part, its last samples: the candidates stop early on it and are scored on their free run over the whole estimation part</source>
        <translation>辨识部分末尾的 %1：候选结构在其上提前停止训练，并按整个辨识部分上的自由运行结果评分</translation>
    </message>
    <message numerus="yes">
        <location line="+76"/>
        <source>Searching %n candidate(s)...</source>
        <translation>
            <numerusform>正在搜索 %n 个候选结构...</numerusform>
        </translation>
    </message>
    <message>
        <location line="+23"/>
        <source>Cancelling: waiting for the fits running...</source>
        <translation>正在取消：等待进行中的拟合结束...</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>ny %1 nu %2 nk %3 h %4</source>
        <translation>ny %1 nu %2 nk %3 h %4</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>ny %1 nu %2 nk %3</source>
        <translation>ny %1 nu %2 nk %3</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>%1 of %2 candidates fitted, %3 s</source>
        <translation>已拟合 %1 / %2 个候选结构，%3 s</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>The search ended without a model: %1</source>
        <translation>搜索结束，未得到模型：%1</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Selected (★): %1, MPO MSE %2 over the estimation part</source>
        <translation>选中（★）：%1，估计部分 MPO MSE %2</translation>
    </message>
    <message numerus="yes">
        <location line="+2"/>
        <source>The mean of the %n best (★, +): %1, MPO MSE %2 over the estimation part (the best alone %3)</source>
        <translation>
            <numerusform>%n 个最佳者的平均（★、+）：%1，估计部分 MPO MSE %2（仅最佳者 %3）</numerusform>
        </translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1; %2 of %3 candidates in %4 s%5</source>
        <translation>%1；%2 / %3 个候选结构，用时 %4 s%5</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> (cancelled: not every candidate was fitted)</source>
        <translation>（已取消：并非所有候选结构都已拟合）</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Added &quot;%1&quot; to the Training dock&apos;s models: OSA test MSE %2</source>
        <translation>已将“%1”加入训练面板的模型：一步预测测试 MSE %2</translation>
    </message>
</context>
<context>
    <name>airmotor::StructureSearchForm</name>
    <message>
        <location filename="../app/docks/structure_search_form.cpp" line="+36"/>
        <source>Candidates</source>
        <translation>候选结构</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Smallest number of past outputs in the regressor</source>
        <translation>回归向量中过去输出个数的最小值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Largest number of past outputs in the regressor</source>
        <translation>回归向量中过去输出个数的最大值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Smallest number of past inputs in the regressor</source>
        <translation>回归向量中过去输入个数的最小值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Largest number of past inputs in the regressor</source>
        <translation>回归向量中过去输入个数的最大值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Smallest input delay, in samples</source>
        <translation>输入延迟的最小值（采样点数）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Largest input delay, in samples</source>
        <translation>输入延迟的最大值（采样点数）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>MLP: the model handed back is the mean of this many best-scored candidates (within 10x the least score), one network of their widest lags; 1: the best candidate alone</source>
        <translation>MLP：返回的模型为得分最佳的这么多个候选结构（在最小得分的 10 倍以内）的平均，作为一个取其最大阶次的网络；1：仅最佳候选结构</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the Training dock&apos;s</source>
        <translation>训练面板的设置</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>MLP and Elman network: the hidden layer sizes to try, a list (5,10,15) or a range (5..20); empty: the Training dock&apos;s</source>
        <translation>MLP 与 Elman 网络：要尝试的隐含层大小，列表（5,10,15）或范围（5..20）；留空：采用训练面板的设置</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>to</source>
        <translation>至</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>ny (output lags)</source>
        <translation>ny（输出阶次）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nu (input lags)</source>
        <translation>nu（输入阶次）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nk (input delay)</source>
        <translation>nk（输入延迟）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Hidden sizes</source>
        <translation>隐含层大小</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Combine the best</source>
        <translation>组合最佳者</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>%1: the range&apos;s start is above its end</source>
        <translation>%1：范围的起点大于终点</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Hidden sizes: expected a list like 5,10,15 or a range like 5..20 (0 to 10000), got &quot;%1&quot;</source>
        <translation>隐含层大小：应为列表（如 5,10,15）或范围（如 5..20，0 至 10000），而输入的是“%1”</translation>
    </message>
</context>
<context>
    <name>airmotor::StructureSearchTable</name>
    <message>
        <location filename="../app/docks/structure_search_table.cpp" line="+74"/>
        <source>(output units)²</source>
        <translation>（输出单位）²</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Hidden</source>
        <translation>隐含层</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Parameters</source>
        <translation>参数</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>MPO MSE</source>
        <translation>MPO MSE</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Held-out MPO MSE</source>
        <translation>留出部分 MPO MSE</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Held-out OSA MSE</source>
        <translation>留出部分 OSA MSE</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time
(s)</source>
        <translation>用时
(s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Error</source>
        <translation>错误</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The candidate&apos;s number in the search order; ★ marks the best</source>
        <translation>候选结构在搜索顺序中的编号；★ 标记最优者</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Neurons in the hidden layer (MLP, Elman network)</source>
        <translation>隐含层神经元数（MLP、Elman 网络）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Free-run (MPO) MSE over the whole estimation part, training and hold-out: the score, the least is selected</source>
        <translation>整个辨识部分（训练与留出）上的自由运行（MPO）MSE：评分，最小者被选中</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Free-run (MPO) MSE on the hold-out of the estimation part alone</source>
        <translation>仅在辨识部分的留出部分上的自由运行（MPO）MSE</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>One-step-ahead (OSA) MSE on the hold-out</source>
        <translation>留出部分上的一步预测（OSA）MSE</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Akaike&apos;s information criterion of the one-step fit on the training part, N ln V + 2p: lower is better</source>
        <translation>训练部分上一步拟合的赤池信息准则，N ln V + 2p：越小越好</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Akaike&apos;s final prediction error, V (N + p) / (N - p)</source>
        <translation>赤池最终预测误差，V (N + p) / (N - p)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time the candidate&apos;s fit took, in seconds</source>
        <translation>该候选结构拟合所用时间（秒）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Why the candidate&apos;s fit failed, or that its free run leaves the estimation record&apos;s output range widened by its span (then it is not selected)</source>
        <translation>该候选结构拟合失败的原因，或其自由运行超出辨识部分输出范围向两侧各扩展一个跨度后的区间（此时不会被选中）</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>cancelled</source>
        <translation>已取消</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>diverges in free run on the estimation record: not selected</source>
        <translation>在辨识部分上自由运行发散：不予选中</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>its linear part has a pole outside the unit circle: it diverges outside its training data, not selected</source>
        <translation>其线性部分有单位圆外的极点：在训练数据之外会发散，不予选中</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>Selected: the least free-run MSE over the estimation part</source>
        <translation>已选中：整个辨识部分上自由运行 MSE 最小者</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The least free-run MSE over the estimation part so far</source>
        <translation>目前整个辨识部分上自由运行 MSE 最小者</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Combined: the model is the mean of the best (★) and these (+)</source>
        <translation>已组合：模型为最佳者（★）与这些（+）的平均</translation>
    </message>
</context>
<context>
    <name>airmotor::TimeSeriesPlot</name>
    <message>
        <location filename="../widgets/plot/time_series_plot.cpp" line="+107"/>
        <source>Outputs</source>
        <translation>输出</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Inputs</source>
        <translation>输入</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Time (s)</source>
        <translation>时间 (s)</translation>
    </message>
    <message>
        <location line="+59"/>
        <source>Reset view</source>
        <translation>重置视图</translation>
    </message>
</context>
<context>
    <name>airmotor::TrainingDock</name>
    <message>
        <location filename="../app/docks/training_dock.cpp" line="+55"/>
        <source>No data set: open one or record one first.</source>
        <translation>无数据集：请先打开或记录一个。</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Train</source>
        <translation>训练</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Delete</source>
        <translation>删除</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save as JSON...</source>
        <translation>另存为 JSON...</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Share of the record used for estimation; the rest is the test part</source>
        <translation>用于辨识的记录比例；其余部分为测试部分</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+106"/>
        <source>NARX MLP</source>
        <translation>NARX MLP</translation>
    </message>
    <message>
        <location line="-105"/>
        <location line="+106"/>
        <source>Elman network</source>
        <translation>Elman 网络</translation>
    </message>
    <message>
        <location line="-105"/>
        <source>Linear ARX</source>
        <translation>线性 ARX</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+105"/>
        <source>ANFIS (first-order TSK)</source>
        <translation>ANFIS（一阶 TSK）</translation>
    </message>
    <message>
        <location line="-100"/>
        <source>ANFIS: membership functions per regressor on a grid over its range; rules = MFs^regressors (2 on 4 regressors: 16 rules)</source>
        <translation>ANFIS：每个回归量在其范围内按网格划分的隶属函数个数；规则数 = 隶属函数数^回归量数（4 个回归量各 2 个：16 条规则）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>ANFIS: the membership functions&apos; shape</source>
        <translation>ANFIS：隶属函数的形状</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The model structure to fit to the estimation part</source>
        <translation>在辨识部分上拟合的模型结构</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ny: number of past outputs y(k-1) ... y(k-ny) in the regressor</source>
        <translation>ny：回归向量中过去输出 y(k-1) ... y(k-ny) 的个数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nu: number of past inputs u(k-nk) ... u(k-nk-nu+1) in the regressor</source>
        <translation>nu：回归向量中过去输入 u(k-nk) ... u(k-nk-nu+1) 的个数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nk: input delay, in samples</source>
        <translation>nk：输入延迟，单位为采样步</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Neurons in the hidden (tansig) layer of the MLP or Elman network</source>
        <translation>MLP 或 Elman 网络隐含层（tansig）的神经元数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Maximum number of training epochs</source>
        <translation>最大训练轮数</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Seeds the random initial weights, so that a training can be repeated</source>
        <translation>随机初始权值的种子，使训练可以重复</translation>
    </message>
    <message>
        <location line="-50"/>
        <source>Linear bypass</source>
        <translation>线性旁路</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Combine (ensemble)</source>
        <translation>组合（集成）</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Search...</source>
        <translation>搜索...</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>Trainings from different random initial weights, combined into one network (Combine) or the one whose free run fits the held-out part best kept</source>
        <translation>从不同随机初始权重进行的多次训练，合并为一个网络（组合），或保留在留出部分上自由运行拟合最好的那一次</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>NARX MLP: y = ARX(regressors) + MLP(regressors), the ARX part started from the least-squares fit and the network&apos;s output weights from zero, trained together: no start is worse than the linear model</source>
        <translation>NARX MLP：y = ARX(回归量) + MLP(回归量)，ARX 部分从最小二乘解开始，网络的输出权重从零开始，二者一起训练：任何起点都不比线性模型差</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>NARX MLP: keep the mean of the restarts&apos; networks, one network of restarts x hidden neurons, instead of the best one (a start whose held-out free run is not finite, is over 10x the best start&apos;s, or whose linear part is unstable is left out): its result varies less from seed to seed than one network&apos;s</source>
        <translation>NARX MLP：保留各次重启网络的平均值（一个含 重启次数 x 隐藏神经元 的网络），而不是最好的那一个（留出部分自由运行不是有限值、超过最佳起点 10 倍或线性部分不稳定的起点被排除）：其结果随种子的变化比单个网络小</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Share of the estimation part held out of training (its last samples): training stops when the error on it has not improved for a while and keeps the best weights, and the restarts are compared on its free run. The test part is never used. 0 = train on all of the estimation part</source>
        <translation>从训练中留出的辨识部分比例（其最后的样本）：当其上的误差一段时间未改善时停止训练并保留最佳权重，各次重启按其上的自由运行比较。从不使用测试部分。0 = 使用全部辨识部分训练</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Train the model on the current data set (Ctrl+T)</source>
        <translation>在当前数据集上训练模型（Ctrl+T）</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stop the training; the best weights so far are kept</source>
        <translation>停止训练；保留迄今为止最好的权值</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Search structure: fit every ny, nu, nk (and hidden size) in given ranges with these settings, score each on the hold-out&apos;s free run, and add the best to the models</source>
        <translation>结构搜索：用这些设置拟合给定范围内的每个 ny、nu、nk（及隐含层大小），按留出部分上的自由运行结果评分，并将最优者加入模型</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Remove the selected model from the list</source>
        <translation>从列表中移除所选模型</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save the selected model as a JSON file</source>
        <translation>将所选模型保存为 JSON 文件</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Levenberg-Marquardt (trainlm)</source>
        <translation>Levenberg-Marquardt（trainlm）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Levenberg-Marquardt, trust region (MINPACK)</source>
        <translation>Levenberg-Marquardt，信赖域（MINPACK）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Bayesian regularisation (trainbr)</source>
        <translation>贝叶斯正则化 (trainbr)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Gradient descent</source>
        <translation>梯度下降</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Gradient descent, adaptive rate</source>
        <translation>梯度下降，自适应学习率</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Trust region (the default): Moré&apos;s rule as MINPACK, which reaches MINPACK&apos;s minima. trainlm: mu x10 / x0.1 as MATLAB (the study&apos;s)</source>
        <translation>信赖域（默认）：与 MINPACK 相同的 Moré 规则，可达到 MINPACK 的极小值。trainlm：与 MATLAB 相同的 mu x10 / x0.1（研究所用）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>ny</source>
        <translation>ny</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>nu</source>
        <translation>nu</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>nk</source>
        <translation>nk</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Data</source>
        <translation>数据</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Estimation share</source>
        <translation>辨识比例</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+172"/>
        <location line="+92"/>
        <source>the rest of the record</source>
        <translation>记录的其余部分</translation>
    </message>
    <message>
        <location line="-262"/>
        <source>Where the test part comes from: the record after the estimation share, or a separate file</source>
        <translation>测试部分的来源：估计比例之后的记录，或单独的文件</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>File...</source>
        <translation>文件...</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Test on a separate record (CSV or MAT with the same channels and sample time); the whole data set then estimates</source>
        <translation>在单独的记录上测试（通道和采样时间相同的 CSV 或 MAT）；整个数据集用于估计</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Clear</source>
        <translation>清除</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Test on the rest of the record again</source>
        <translation>重新在记录的其余部分上测试</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+10"/>
        <source>Test data</source>
        <translation>测试数据</translation>
    </message>
    <message>
        <location line="-9"/>
        <source>Data (*.csv *.txt *.mat)</source>
        <translation>数据 (*.csv *.txt *.mat)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Cannot use the test file</source>
        <translation>无法使用该测试文件</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Study</source>
        <translation>研究</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The study&apos;s settings for one of its models, as airmotor paper trains it: the estimation half, the lags, neurons or membership functions, the epochs and the hold-out, from the seed below</source>
        <translation>研究中某个模型的设置，与 airmotor paper 的训练方式相同：估计半段、滞后、神经元或隶属函数、训练轮数和保留部分，使用下方的种子</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Model</source>
        <translation>模型</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Lags</source>
        <translation>阶次/延迟</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Hidden neurons</source>
        <translation>隐含层神经元</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>MFs per regressor</source>
        <translation>每个回归量的隶属函数数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Algorithm</source>
        <translation>算法</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Epochs</source>
        <translation>训练轮数</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Restarts</source>
        <translation>重启次数</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Free-run epochs</source>
        <translation>自由运行训练轮数</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>After the one-step-ahead epochs, this many more on the free-run (MPO) error, so that the model does not drift in free run (NARX MLP with ny &gt;= 1; 0 = off)</source>
        <translation>在一步预测训练之后，再按自由运行（MPO）误差训练这么多轮，使模型在自由运行时不漂移（适用于 ny &gt;= 1 的 NARX MLP；0 = 关闭）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Seed</source>
        <translation>随机种子</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Hold-out share</source>
        <translation>留出比例</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Trained models (double-click to rename):</source>
        <translation>已训练的模型（双击重命名）：</translation>
    </message>
    <message>
        <location line="+66"/>
        <source>Open or record a data set first: the others estimate with it.</source>
        <translation>请先打开或记录一个数据集：其他数据集与它一起估计。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1 is the data set on display: it estimates already.</source>
        <translation>%1 是当前显示的数据集：它已在估计中。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Cannot estimate on these data sets together: %1</source>
        <translation>无法在这些数据集上共同估计：%1</translation>
    </message>
    <message>
        <location line="+22"/>
        <location line="+92"/>
        <source>the rest of the records</source>
        <translation>其余记录</translation>
    </message>
    <message>
        <location line="-90"/>
        <location line="+40"/>
        <location line="+25"/>
        <source>%1 (%2 samples)</source>
        <translation>%1（%2 个样本）</translation>
    </message>
    <message numerus="yes">
        <location line="-55"/>
        <source>%1 and %n more data set(s) (%2 samples in all)</source>
        <translation>
            <numerusform>%1 及另外 %n 个数据集（共 %2 个样本）</numerusform>
        </translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Estimated on together, each from its own initial conditions: %1</source>
        <translation>共同估计，每个都从自己的初始条件开始：%1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Open or record a data set first: the test file is read with its channels.</source>
        <translation>请先打开或记录一个数据集：测试文件按其通道读取。</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Open or record a data set first.</source>
        <translation>请先打开或录制一个数据集。</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1 has other channels than the data set %2: it cannot test its models.</source>
        <translation>%1 的通道与数据集 %2 不同：无法用它测试其模型。</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>%1: its sample time %2 s is not the data set&apos;s %3 s</source>
        <translation>%1：其采样时间 %2 s 与数据集的 %3 s 不同</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Testing on %1; the whole data set estimates.</source>
        <translation>在 %1 上测试；整个数据集用于估计。</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Open or record a data set with inputs and an output first.</source>
        <translation>请先打开或记录一个包含输入和输出的数据集。</translation>
    </message>
    <message>
        <location line="+136"/>
        <source>normalised</source>
        <translation>归一化</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>output units²</source>
        <translation>输出单位²</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>mu</source>
        <translation>mu</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>step size</source>
        <translation>步长</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>learning rate</source>
        <translation>学习率</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Training a model for each of the %1 outputs (the curve: the first)...</source>
        <translation>正在为 %1 个输出各训练一个模型（曲线：第一个）...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Training...</source>
        <translation>正在训练...</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Epoch %1, training MSE %2, %3 s</source>
        <translation>第 %1 轮，训练 MSE %2，%3 s</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>Training failed: %1</source>
        <translation>训练失败：%1</translation>
    </message>
    <message>
        <location line="+17"/>
        <source> (cancelled after epoch %1)</source>
        <translation>（第 %1 轮后取消）</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>; the mean of %1 starts (the epochs are the best start&apos;s)</source>
        <translation>；%1 个起点的平均值（轮次为最佳起点的）</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>%1 %2 after %3 epochs</source>
        <translation>%1 %2（%3 轮后）</translation>
    </message>
    <message>
        <location line="+8"/>
        <source> (cancelled)</source>
        <translation>（已取消）</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A model of %1 outputs, %2 s; OSA test MSE %3</source>
        <translation>%1 个输出的模型，%2 s；OSA 测试 MSE %3</translation>
    </message>
    <message>
        <location line="-5"/>
        <location filename="../app/docks/training_dock_models.cpp" line="+26"/>
        <source>%1 %2 #%3</source>
        <translation>%1 %2 #%3</translation>
    </message>
    <message>
        <location line="-32"/>
        <source>%1 after %2 epochs (%3), %4 s; OSA test MSE %5</source>
        <translation>%1，经过 %2 轮（%3），%4 s；一步预测测试 MSE %5</translation>
    </message>
    <message>
        <location filename="../app/docks/training_dock_models.cpp" line="+33"/>
        <source>No such model.</source>
        <translation>没有该模型。</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>A model needs a name; it stays &quot;%1&quot;.</source>
        <translation>模型需要名称；仍为“%1”。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Another model is called &quot;%1&quot;; &quot;%2&quot; keeps its name.</source>
        <translation>已有模型名为“%1”；“%2”保留原名。</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Save model</source>
        <translation>保存模型</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Models (*.json)</source>
        <translation>模型 (*.json)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Save failed</source>
        <translation>保存失败</translation>
    </message>
</context>
<context>
    <name>airmotor::TrainingPlot</name>
    <message>
        <location filename="../widgets/plot/training_plot.cpp" line="+57"/>
        <location line="+27"/>
        <source>MSE (%1)</source>
        <translation>MSE（%1）</translation>
    </message>
    <message>
        <location line="-27"/>
        <source>normalised</source>
        <translation>归一化</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>mu, gradient</source>
        <translation>mu，梯度</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Epoch</source>
        <translation>训练轮次</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Training</source>
        <translation>训练</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Validation</source>
        <translation>验证</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>mu</source>
        <translation>mu</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Gradient norm</source>
        <translation>梯度范数</translation>
    </message>
</context>
<context>
    <name>airmotor::ValidationDock</name>
    <message>
        <location filename="../app/docks/validation_dock.cpp" line="+30"/>
        <source>No data set yet: open or record one.</source>
        <translation>尚无数据集：请打开或记录一个。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Load model...</source>
        <translation>加载模型...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Validate</source>
        <translation>验证</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Share of the record that is the estimation part; the rest is test</source>
        <translation>记录中作为辨识部分的比例；其余为测试部分</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Correlation tests at lags -L..L</source>
        <translation>在滞后 -L..L 上进行相关性检验</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Models to validate: trained ones join here; tick the ones to compare</source>
        <translation>待验证的模型：训练好的模型会加入此处；勾选要比较的模型</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Add a model saved as JSON or .fis</source>
        <translation>添加以 JSON 或 .fis 保存的模型</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Validate the ticked models on the data set (OSA and free run; Ctrl+Shift+V)</source>
        <translation>在数据集上验证勾选的模型（一步预测与自由运行；Ctrl+Shift+V）</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Data</source>
        <translation>数据</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Lags</source>
        <translation>阶次/延迟</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Estimation share</source>
        <translation>辨识比例</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Models</source>
        <translation>模型</translation>
    </message>
    <message numerus="yes">
        <location line="+31"/>
        <source>%1 (%n sample(s))</source>
        <translation>
            <numerusform>%1（%n 个样本）</numerusform>
        </translation>
    </message>
    <message>
        <location line="+117"/>
        <source>Open or record a data set with inputs and an output first.</source>
        <translation>请先打开或记录一个包含输入和输出的数据集。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Train a model or load one, and tick it.</source>
        <translation>训练或加载一个模型，并勾选它。</translation>
    </message>
    <message numerus="yes">
        <location line="+17"/>
        <source>Validating %n model(s)...</source>
        <translation>
            <numerusform>正在验证 %n 个模型...</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location line="+54"/>
        <source>Validated %n model(s) on %1.</source>
        <translation>
            <numerusform>已在 %1 上验证 %n 个模型。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+18"/>
        <source>%1: the free run DIVERGED on the %2 part (not finite, or outside the estimation output&apos;s range widened by its span): it is no prediction, and every correlation test fails.</source>
        <translation>%1：自由运行在%2部分已发散（非有限值，或超出辨识部分输出范围向两侧各扩展一个跨度后的区间）：它不是预测，所有相关性检验均不通过。</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>%1 is UNSTABLE: a pole of A(q) lies on or outside the unit circle (largest |pole| %2).</source>
        <translation>%1 不稳定：A(q) 的一个极点位于单位圆上或单位圆外（最大 |极点| %2）。</translation>
    </message>
    <message>
        <location line="-13"/>
        <source>estimation</source>
        <translation>辨识</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>test</source>
        <translation>测试</translation>
    </message>
    <message numerus="yes">
        <location line="-225"/>
        <source>Copied the table (%n row(s)).</source>
        <translation>
            <numerusform>已复制表格（%n 行）。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+296"/>
        <source>Load model</source>
        <translation>加载模型</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Models (*.json *.fis)</source>
        <translation>模型 (*.json *.fis)</translation>
    </message>
</context>
<context>
    <name>airmotor::ValidationResults</name>
    <message>
        <location filename="../app/docks/validation_results.cpp" line="+38"/>
        <source>ITAE</source>
        <translation>ITAE</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>IAE</source>
        <translation>IAE</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>ISE</source>
        <translation>ISE</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>SSE</source>
        <translation>SSE</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>MSE</source>
        <translation>MSE</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>RMSE</source>
        <translation>RMSE</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>NDEI</source>
        <translation>NDEI</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Fit %</source>
        <translation>拟合度 %</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>R²</source>
        <translation>R²</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>max |e|</source>
        <translation>max |e|</translation>
    </message>
    <message>
        <location line="+47"/>
        <source>Predictions</source>
        <translation>预测</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Metrics</source>
        <translation>误差指标</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Correlation tests</source>
        <translation>相关性检验</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Horizons</source>
        <translation>预测步长</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Fit k samples ahead, from one step ahead to the free run</source>
        <translation>超前 k 步的拟合度，从一步超前到自由运行</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Static map</source>
        <translation>静态特性</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Model</source>
        <translation>模型</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Part</source>
        <translation>部分</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Prediction</source>
        <translation>预测</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Tests passed</source>
        <translation>通过的检验</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Errors on the output&apos;s own scale; click a header to sort</source>
        <translation>误差以输出本身的量纲表示；点击表头排序</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Copy as text</source>
        <translation>复制为文本</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Copy as CSV</source>
        <translation>复制为 CSV</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tab-separated, for a spreadsheet or a report</source>
        <translation>制表符分隔，用于电子表格或报告</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Comma-separated values</source>
        <translation>逗号分隔值</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Save as CSV...</source>
        <translation>另存为 CSV...</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Write the table to a CSV file</source>
        <translation>将表格写入 CSV 文件</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>OSA residual, estimation part</source>
        <translation>一步预测残差，辨识部分</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>OSA residual, test part</source>
        <translation>一步预测残差，测试部分</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Free-run residual, estimation part</source>
        <translation>自由运行残差，辨识部分</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Free-run residual, test part</source>
        <translation>自由运行残差，测试部分</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Whose residuals the tests show</source>
        <translation>检验显示哪个模型的残差</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Which residual the tests show</source>
        <translation>检验显示哪种残差</translation>
    </message>
    <message>
        <location line="+55"/>
        <source>%1, test part</source>
        <translation>%1，测试部分</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>%1, estimation part</source>
        <translation>%1，估计部分</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Fit k samples ahead (1 = one step ahead)</source>
        <translation>超前 k 步的拟合度（1 = 一步超前）</translation>
    </message>
    <message>
        <location line="+22"/>
        <location line="+12"/>
        <source>y&apos;s unit</source>
        <translation>y 的单位</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>Errors on each output&apos;s own scale (%1): IAE in its unit·s, ITAE in its unit·s², ISE in its unit²·s, SSE and MSE in its unit², RMSE and max |e| in its unit; NDEI, fit % and R² have no unit. Tests passed: of the five correlation tests at the 95 % level.</source>
        <translation>误差按各输出自身的量纲（%1）：IAE 单位为其单位·s，ITAE 为其单位·s²，ISE 为其单位²·s，SSE 和 MSE 为其单位²，RMSE 和最大 |e| 为其单位；NDEI、拟合 % 和 R² 无单位。通过的检验：95 % 水平下五项相关检验中的个数。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Errors on the output&apos;s scale: IAE in %1·s, ITAE in %1·s², ISE in (%1)²·s, SSE and MSE in (%1)², RMSE and max |e| in %1; NDEI, fit % and R² have no unit. Tests passed: of the five correlation tests at the 95 % level.</source>
        <translation>误差以输出的量纲表示：IAE 单位为 %1·s，ITAE 为 %1·s²，ISE 为 (%1)²·s，SSE 和 MSE 为 (%1)²，RMSE 和 max |e| 为 %1；NDEI、拟合度 % 和 R² 无单位。通过的检验：在 95 % 置信水平下五项相关性检验中通过的项数。</translation>
    </message>
    <message>
        <location line="+13"/>
        <location line="+1"/>
        <source>estimation</source>
        <translation>辨识</translation>
    </message>
    <message>
        <location line="-1"/>
        <location line="+2"/>
        <location line="+82"/>
        <source>OSA</source>
        <translation>一步预测</translation>
    </message>
    <message>
        <location line="-83"/>
        <location line="+2"/>
        <location line="+81"/>
        <source>MPO</source>
        <translation>自由运行</translation>
    </message>
    <message>
        <location line="-82"/>
        <location line="+1"/>
        <source>test</source>
        <translation>测试</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>diverged</source>
        <translation>已发散</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>not computed</source>
        <translation>未计算</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 of 5</source>
        <translation>%1 / 5</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>measured %1</source>
        <translation>测量值 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>measured</source>
        <translation>实测</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>, test fit %1 %</source>
        <translation>，测试拟合度 %1 %</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>One-step-ahead prediction (OSA)</source>
        <translation>一步预测（OSA）</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Free-run prediction (MPO)</source>
        <translation>自由运行预测（MPO）</translation>
    </message>
</context>
<context>
    <name>airmotor::ValidationStaticMap</name>
    <message>
        <location filename="../app/docks/validation_static_map.cpp" line="+133"/>
        <source>The model whose static map is swept beside the plant&apos;s</source>
        <translation>要扫描其静态特性、并与被控对象的静态特性并列显示的模型</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Steady output against constant input: solid with circles while the input rises, dashed with triangles while it falls. Double-click to fit; right-click to export.</source>
        <translation>稳态输出与恒定输入的关系：输入递增时为带圆圈的实线，递减时为带三角形的虚线。双击适配视图；右键单击导出。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Where the model&apos;s steady output is furthest from the plant&apos;s: a model identified from a few input levels can be far off between them, where a controller works</source>
        <translation>模型的稳态输出与被控对象相差最大之处：仅由少数几级输入辨识的模型，在各级之间可能偏差很大，而控制器恰恰工作在那里</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Model</source>
        <translation>模型</translation>
    </message>
    <message>
        <location line="+96"/>
        <source>Open or record a data set with an input and an output to see a model&apos;s static map beside the plant&apos;s.</source>
        <translation>打开或记录一个包含输入和输出的数据集，以查看模型的静态特性与被控对象的静态特性并列对比。</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Train or load a model to see its static map.</source>
        <translation>训练或加载一个模型以查看其静态特性。</translation>
    </message>
    <message numerus="yes">
        <location line="+25"/>
        <source>Sweeping %1 over %n level(s) up and down...</source>
        <translation>
            <numerusform>正在扫描 %1，共 %n 级，先递增后递减...</numerusform>
        </translation>
    </message>
    <message>
        <location line="+35"/>
        <source>No static map of %1: %2</source>
        <translation>无法得到 %1 的静态特性：%2</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Constant input %1</source>
        <translation>恒定输入 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Constant input</source>
        <translation>恒定输入</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Steady output %1</source>
        <translation>稳态输出 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Steady output</source>
        <translation>稳态输出</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>model %1</source>
        <translation>模型 %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>plant %1</source>
        <translation>被控对象 %1</translation>
    </message>
    <message numerus="yes">
        <location line="+5"/>
        <source>%1 run as a plant over its training input range, %2 .. %3 %4: %n level(s) up and down, each held %5 s, the output averaged over its last %6 s.</source>
        <translation>
            <numerusform>%1 作为被控对象在其训练输入范围 %2 .. %3 %4 内运行：共 %n 级，先递增后递减，每级保持 %5 s，输出取最后 %6 s 的平均值。</numerusform>
        </translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Plant map: the simulator %1, opened afresh (seed %2) at the data set&apos;s sample time, %3 s, and swept over the same levels.</source>
        <translation>被控对象的静态特性：仿真器 %1 以数据集的采样时间 %3 s 重新打开（随机种子 %2），并在相同的各级上扫描。</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No plant map: the simulator %1 could not be swept: %2</source>
        <translation>无被控对象的静态特性：无法扫描仿真器 %1：%2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>No plant map: the data set came from &apos;%1&apos;, which is no simulator preset (%2); only the simulator&apos;s static map can be swept here.</source>
        <translation>无被控对象的静态特性：数据集来自“%1”，它不是仿真器预设（%2）；此处只能扫描仿真器的静态特性。</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>No plant map: the data set does not say which plant it came from (its metadata has no &apos;plant&apos;; a CSV file from elsewhere, say), so there is no plant to sweep beside the model.</source>
        <translation>无被控对象的静态特性：数据集未说明其来自哪个被控对象（其元数据中没有“plant”，例如来自别处的 CSV 文件），因此没有可与模型并列扫描的被控对象。</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Largest |model − plant| difference: %1 %2, at u = %3 %4 on the %5 sweep (model %6, plant %7).</source>
        <translation>|模型 − 被控对象| 最大差值：%1 %2，位于%5扫描中 u = %3 %4 处（模型 %6，被控对象 %7）。</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>rising</source>
        <translation>递增</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>falling</source>
        <translation>递减</translation>
    </message>
</context>
</TS>
