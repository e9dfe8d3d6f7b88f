demcal_module(NAME demcal_refsolver EXPORT_NAME refsolver
  PUBLIC_DEPS demcal_io Eigen3::Eigen
  PRIVATE_DEPS fmt::fmt)
