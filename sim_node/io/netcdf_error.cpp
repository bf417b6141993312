// See netcdf_error.hpp.
#include "io/netcdf_error.hpp"

#include <netcdf.h>

namespace ves::io {

void check_netcdf(int status, const std::string& operation, const std::string& path) {
  if (status == NC_NOERR) return;
  throw NetcdfError(operation + " on '" + path + "': " + nc_strerror(status), status);
}

}  // namespace ves::io
