// Errors from the netCDF C library, turned into exceptions that name the file, the operation
// and netCDF's own message (nc_strerror).
#pragma once

#include <stdexcept>
#include <string>

namespace ves::io {

// A failed netCDF call: what() = "<operation> on '<path>': <nc_strerror(status)>"; status()
// is the netCDF status code (NC_ENOTVAR, NC_EHDFERR, ...).
class NetcdfError : public std::runtime_error {
 public:
  NetcdfError(const std::string& message, int status)
      : std::runtime_error(message), status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};

// Throws NetcdfError when status != NC_NOERR.
void check_netcdf(int status, const std::string& operation, const std::string& path);

}  // namespace ves::io
