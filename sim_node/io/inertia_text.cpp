#include "io/inertia_text.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>
#include <vector>

#include "physics/common/inertia_tensor.hpp"

namespace ves::io {

namespace {

std::string trimmed(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

// The comma-separated numbers of text, or the reason they are not numbers.
std::string parse_numbers(const std::string& text, std::vector<double>& numbers) {
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string field =
        trimmed(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    const char* first = field.data();
    const char* last = field.data() + field.size();
    if (first != last && *first == '+') ++first;
    double v = 0.0;
    const auto res = std::from_chars(first, last, v, std::chars_format::general);
    const std::string which =
        "component " + std::to_string(numbers.size() + 1) + " (\"" + field + "\")";
    if (field.empty() || res.ec == std::errc::invalid_argument || res.ptr != last)
      return which + " is not a number";
    if (res.ec == std::errc::result_out_of_range || !std::isfinite(v))
      return which + " is not a finite number";
    numbers.push_back(v);
    if (comma == std::string::npos) return "";
    start = comma + 1;
  }
}

}  // namespace

std::string parse_inertia_tensor_text(const std::string& text, Mat3& tensor_kg_m2) {
  const std::string t = trimmed(text);
  if (t.empty()) {
    tensor_kg_m2.setZero();
    return "";
  }
  std::vector<double> c;
  const std::string not_numbers = parse_numbers(t, c);
  if (!not_numbers.empty()) return not_numbers;
  Mat3 I = Mat3::Zero();
  if (c.size() == 3) {
    I.diagonal() = Vec3(c[0], c[1], c[2]);
  } else if (c.size() == 6) {
    I << c[0], c[3], c[4],  //
        c[3], c[1], c[5],   //
        c[4], c[5], c[2];
  } else {
    return "expected 3 principal moments \"Ixx,Iyy,Izz\" or 6 components "
           "\"Ixx,Iyy,Izz,Ixy,Ixz,Iyz\" [kg m^2], got " +
           std::to_string(c.size()) + " numbers";
  }
  const std::string problem = inertia_tensor_problem(I);
  if (!problem.empty()) return problem;
  tensor_kg_m2 = I;
  return "";
}

}  // namespace ves::io
