demcal_module(NAME demcal_calib EXPORT_NAME calib
  PUBLIC_DEPS demcal_io demcal_refsolver Eigen3::Eigen
  PRIVATE_DEPS Ceres::ceres fmt::fmt nlohmann_json::nlohmann_json Boost::boost)
# The campaign reader shares io's XML diagnostics helper (tinyxml2 in its API: not installed).
target_include_directories(demcal_calib PRIVATE ${PROJECT_SOURCE_DIR}/io/src)
target_link_libraries(demcal_calib PRIVATE tinyxml2::tinyxml2)
