demcal_module(NAME demcal_calib EXPORT_NAME calib
  PUBLIC_DEPS demcal_io demcal_refsolver Eigen3::Eigen
  PRIVATE_DEPS Ceres::ceres fmt::fmt nlohmann_json::nlohmann_json Boost::boost)
