# report: a run's and a batch's report.html (self-contained, offline) and
# their charts as SVG, from the run's results, history and world.
hemuro_layer(hemuro_report
  SOURCES batch_report.cpp chart_parts.cpp charts.cpp compare_report.cpp fleet_charts.cpp html.cpp map.cpp palette.cpp
          plan_page.cpp robot_pages.cpp run_facts.cpp run_report.cpp run_story.cpp run_tables.cpp svg.cpp
  DEPENDS hemuro_config hemuro_history hemuro_physics hemuro_runtime)
