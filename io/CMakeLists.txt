demcal_module(NAME demcal_io EXPORT_NAME io
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS tinyxml2::tinyxml2 fmt::fmt nlohmann_json::nlohmann_json)
