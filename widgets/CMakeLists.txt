# airmotor_widgets: reusable widgets on QCustomPlot. Knows core and io types, not the app:
# only this folder is on its include path ("plot/time_series_plot.h").
add_library(airmotor_widgets STATIC
  plot/time_series_plot.h plot/time_series_plot.cpp
  plot/plot_export.h plot/plot_export.cpp
  plot/presentation.h plot/presentation.cpp
  plot/frozen_column.h plot/frozen_column.cpp
  plot/table_export.h plot/table_export.cpp
  plot/static_map_plot.h plot/static_map_plot.cpp
  plot/training_plot.h plot/training_plot.cpp
  plot/validation_plots.h plot/validation_plots.cpp
  plot/step_response_plot.h plot/step_response_plot.cpp
  plot/step_metrics_table.h plot/step_metrics_table.cpp
  plot/value_text.h
  settings/preference.h
  report/report_document.h report/report_document.cpp
  report/report_layout.h report/report_layout.cpp
  report/report_pdf.cpp
  report/report_html.cpp
  excitation/excitation_designer.h excitation/excitation_designer.cpp
  anfis/membership_editor.h anfis/membership_editor.cpp
  anfis/anfis_tables.h anfis/anfis_tables.cpp
  anfis/anfis_surface.h anfis/anfis_surface.cpp
)
set_target_properties(airmotor_widgets PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
target_include_directories(airmotor_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(airmotor_widgets PUBLIC airmotor_io Qt6::Widgets Qt6::Svg Qt6::PrintSupport
                                              QCustomPlotQt6::QCustomPlotQt6)
# qcustomplot.h is shared by Debian's Qt 5 and Qt 6 builds; this selects the Qt 6 one's ABI.
target_compile_definitions(airmotor_widgets PUBLIC QCUSTOMPLOT_USE_LIBRARY)
airmotor_unity(airmotor_widgets)
airmotor_pch(airmotor_widgets ${airmotor_pch_plots} ${airmotor_pch_qtcore} ${airmotor_pch_eigen}
             ${airmotor_pch_std})
