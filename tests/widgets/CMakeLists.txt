ridescope_gtest(test_widgets GUI
  SOURCES
    test_plot_area.cpp
    test_plot_decimation.cpp
    test_plot_layout.cpp
    test_channel_browser.cpp
    test_range_stats_panel.cpp
    test_scenario_editor.cpp
    test_load_views.cpp
  LIBS ridescope::widgets Qt6::Test)
