// Tests of the netCDF state-file helper (sim_node/io/state_file): bitwise round trip of doubles
// (including -0.0, subnormals, extremes, infinities and the canonical quiet NaN), int64 arrays,
// strings and attributes, shapes, atomic commit, and the errors for a missing, truncated,
// corrupt or foreign file, a missing variable, a wrong type or shape, a model mismatch.
#include "io/state_file.hpp"

#include <gtest/gtest.h>
#include <netcdf.h>
#include <unistd.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using ves::io::StateFileError;
using ves::io::StateFileReader;
using ves::io::StateFileWriter;
using Kind = ves::io::StateFileError::Kind;

namespace {

std::string temp_path(const char* tag) {
  return "/tmp/ves_state_" + std::string(tag) + "_" + std::to_string(getpid()) + ".nc";
}

std::uint64_t bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

double from_bits(std::uint64_t b) {
  double v = 0.0;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

// Doubles that break careless serialisation.
std::vector<double> awkward_doubles() {
  std::vector<double> v = {0.0,
                           -0.0,
                           1.0,
                           -1.0,
                           M_PI,
                           1.0 / 3.0,
                           std::numeric_limits<double>::denorm_min(),
                           -std::numeric_limits<double>::denorm_min(),
                           DBL_MIN,
                           DBL_MIN / 3.0,  // subnormal
                           DBL_MAX,
                           -DBL_MAX,
                           DBL_EPSILON,
                           1.0 + DBL_EPSILON,
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN(),
                           9.969209968386869e36};  // netCDF's default double fill value
  // Random bit patterns, NaN payloads excluded.
  std::mt19937_64 rng(12345);
  while (v.size() < 200) {
    const double d = from_bits(rng());
    if (!std::isnan(d)) v.push_back(d);
  }
  return v;
}

template <typename F>
StateFileError::Kind error_kind(F f, std::string* message = nullptr) {
  try {
    f();
  } catch (const StateFileError& e) {
    if (message) *message = e.what();
    return e.kind();
  }
  ADD_FAILURE() << "no StateFileError thrown";
  return Kind::kBadArgument;
}

void write_sample(const std::string& path) {
  StateFileWriter w(path);
  w.put_doubles("values", awkward_doubles());
  w.put_doubles("positions", std::vector<double>{1, 2, 3, 4, 5, 6}, {2, 3});
  w.put_doubles("empty", std::vector<double>{});
  w.put_int64s("counters", {0, -1, std::numeric_limits<std::int64_t>::max(),
                            std::numeric_limits<std::int64_t>::min(), 42});
  w.put_string("model_source", "vesCreateBody(\"box\", {mass=1})\n-- ünïcode");
  w.put_attribute("model_signature", "sha256:abc");
  w.put_attribute("time_s", 1234.5);
  w.put_attribute("step_count", std::int64_t{9007199254740993});  // not exact as a double
  w.commit();
}

}  // namespace

TEST(StateFile, BitwiseRoundTripOfEverything) {
  const std::string path = temp_path("roundtrip");
  write_sample(path);
  EXPECT_EQ(access((path + ".part").c_str(), F_OK), -1);  // renamed away
  StateFileReader r(path);
  const auto expected = awkward_doubles();
  const auto got = r.get_doubles("values");
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(bits(got[i]), bits(expected[i])) << "index " << i << " value " << expected[i];
  }
  EXPECT_EQ(r.shape("positions"), (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(r.get_doubles("positions", {2, 3}), (std::vector<double>{1, 2, 3, 4, 5, 6}));
  double buffer[6] = {};
  r.get_doubles("positions", buffer, 6);
  EXPECT_EQ(buffer[5], 6.0);
  EXPECT_TRUE(r.get_doubles("empty").empty());
  EXPECT_EQ(r.get_int64s("counters"),
            (std::vector<std::int64_t>{0, -1, std::numeric_limits<std::int64_t>::max(),
                                       std::numeric_limits<std::int64_t>::min(), 42}));
  EXPECT_EQ(r.get_string("model_source"), "vesCreateBody(\"box\", {mass=1})\n-- ünïcode");
  EXPECT_EQ(r.get_string_attribute("model_signature"), "sha256:abc");
  EXPECT_EQ(r.get_double_attribute("time_s"), 1234.5);
  EXPECT_EQ(r.get_int64_attribute("step_count"), 9007199254740993LL);
  EXPECT_TRUE(r.has_variable("values"));
  EXPECT_FALSE(r.has_variable("nope"));
  EXPECT_TRUE(r.has_attribute("time_s"));
  EXPECT_NO_THROW(r.require_string_attribute("model_signature", "sha256:abc"));
  std::remove(path.c_str());
}

TEST(StateFile, ReadingErrorsAreClassifiedAndNamed) {
  const std::string path = temp_path("errors");
  write_sample(path);
  StateFileReader r(path);
  std::string msg;
  EXPECT_EQ(error_kind([&] { r.get_doubles("velocity"); }, &msg), Kind::kMissingVariable);
  EXPECT_NE(msg.find("velocity"), std::string::npos) << msg;
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_EQ(error_kind([&] { r.get_doubles("positions", {3, 2}); }, &msg), Kind::kShapeMismatch);
  EXPECT_NE(msg.find("(2, 3)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(3, 2)"), std::string::npos) << msg;
  double small[4];
  EXPECT_EQ(error_kind([&] { r.get_doubles("positions", small, 4); }), Kind::kShapeMismatch);
  EXPECT_EQ(error_kind([&] { r.get_doubles("counters"); }, &msg), Kind::kTypeMismatch);
  EXPECT_NE(msg.find("int64"), std::string::npos) << msg;
  EXPECT_EQ(error_kind([&] { r.get_int64s("counters", {4}); }), Kind::kShapeMismatch);
  EXPECT_EQ(error_kind([&] { r.get_string("values"); }), Kind::kTypeMismatch);
  EXPECT_EQ(error_kind([&] { r.get_double_attribute("nope"); }), Kind::kMissingVariable);
  EXPECT_EQ(error_kind([&] { r.get_int64_attribute("time_s"); }), Kind::kTypeMismatch);
  EXPECT_EQ(error_kind([&] { r.require_string_attribute("model_signature", "sha256:xyz"); }, &msg),
            Kind::kSignatureMismatch);
  EXPECT_NE(msg.find("sha256:abc"), std::string::npos) << msg;
  EXPECT_NE(msg.find("sha256:xyz"), std::string::npos) << msg;
  std::remove(path.c_str());
}

TEST(StateFile, MissingTruncatedCorruptAndForeignFiles) {
  std::string msg;
  EXPECT_EQ(error_kind([] { StateFileReader r("/tmp/ves_no_such_state.nc"); }, &msg),
            Kind::kMissingFile);
  EXPECT_NE(msg.find("/tmp/ves_no_such_state.nc"), std::string::npos) << msg;

  const std::string path = temp_path("truncate");
  write_sample(path);
  std::ifstream in(path, std::ios::binary);
  std::string full;
  char buf[4096];
  while (in.read(buf, sizeof buf) || in.gcount() > 0)
    full.append(buf, static_cast<std::size_t>(in.gcount()));
  ASSERT_GT(full.size(), 1000u);
  const std::string damaged = temp_path("damaged");
  // Truncated at several points, empty, and garbage: never a crash, always kCorrupt, or (when
  // the header survives but data does not) an error on reading the variable.
  for (std::size_t keep :
       {std::size_t{0}, std::size_t{8}, std::size_t{100}, full.size() / 2, full.size() - 100}) {
    std::ofstream(damaged, std::ios::binary | std::ios::trunc)
        .write(full.data(), static_cast<std::streamsize>(keep));
    const Kind k = error_kind(
        [&] {
          StateFileReader r(damaged);
          r.get_doubles("values");
          r.get_int64s("counters");
          r.get_string("model_source");
        },
        &msg);
    EXPECT_EQ(k, Kind::kCorrupt) << "kept " << keep << " bytes: " << msg;
    EXPECT_NE(msg.find(damaged), std::string::npos) << msg;
  }
  std::ofstream(damaged, std::ios::trunc) << "this is not a netCDF file at all\n";
  EXPECT_EQ(error_kind([&] { StateFileReader r(damaged); }, &msg), Kind::kCorrupt);
  EXPECT_NE(msg.find(nc_strerror(NC_ENOTNC)), std::string::npos) << msg;

  // A valid netCDF file that is not a state file.
  int ncid = -1;
  ASSERT_EQ(nc_create(damaged.c_str(), NC_NETCDF4 | NC_CLOBBER, &ncid), NC_NOERR);
  nc_close(ncid);
  EXPECT_EQ(error_kind([&] { StateFileReader r(damaged); }, &msg), Kind::kNotAStateFile);
  std::remove(damaged.c_str());
  std::remove(path.c_str());
}

TEST(StateFile, CommitIsAtomicAndUncommittedDumpsVanish) {
  const std::string path = temp_path("atomic");
  write_sample(path);
  {
    // A second dump that is abandoned (e.g. an exception mid-dump) leaves the first intact.
    StateFileWriter w(path);
    w.put_attribute("model_signature", "other");
    EXPECT_EQ(access((path + ".part").c_str(), F_OK), 0);
  }
  EXPECT_EQ(access((path + ".part").c_str(), F_OK), -1);
  StateFileReader r(path);
  EXPECT_EQ(r.get_string_attribute("model_signature"), "sha256:abc");
  std::remove(path.c_str());
}

TEST(StateFile, WriterRejectsBadArguments) {
  const std::string path = temp_path("badargs");
  StateFileWriter w(path);
  EXPECT_EQ(error_kind([&] {
              w.put_doubles("x", std::vector<double>{1, 2, 3}, {2, 2});
            }),
            Kind::kBadArgument);
  EXPECT_EQ(error_kind([&] { w.put_doubles("bad name", std::vector<double>{1}); }),
            Kind::kBadArgument);
  w.put_doubles("x", std::vector<double>{1});
  EXPECT_EQ(error_kind([&] { w.put_doubles("x", std::vector<double>{2}); }), Kind::kBadArgument);
  w.commit();
  EXPECT_EQ(error_kind([&] { w.put_attribute("late", 1.0); }), Kind::kBadArgument);
  EXPECT_EQ(error_kind([] { StateFileWriter bad("/nonexistent_dir_ves/state.nc"); }),
            Kind::kWriteFailed);
  std::remove(path.c_str());
}

// The content checksum: one flipped bit in a variable's data, or an edited attribute, and the
// file is refused as corrupted (a file that netCDF itself reads without complaint).
TEST(StateFile, ContentChecksumCatchesAFlippedBitAndAnEditedAttribute) {
  const std::string path = temp_path("sum");
  // A recognisable pattern in the data, stored raw (no compression) by HDF5.
  const double marker = 1.2345678901234567e-300;
  std::vector<double> values(64, marker);
  {
    StateFileWriter w(path);
    w.put_doubles("values", values);
    w.put_bytes("blob", {1, 2, 3, 4, 5});
    w.put_attribute("engine", "string");
    w.commit();
  }
  {
    StateFileReader ok(path);
    EXPECT_EQ(ok.get_bytes("blob").size(), 5u);
  }
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream all;
    all << in.rdbuf();
    bytes = all.str();
  }
  const std::string pattern(reinterpret_cast<const char*>(&marker), sizeof marker);
  const std::size_t at = bytes.find(pattern);
  ASSERT_NE(at, std::string::npos) << "the data is not stored raw";
  const auto write_copy = [&](const std::string& text, const char* tag) {
    const std::string copy = temp_path(tag);
    std::ofstream(copy, std::ios::binary) << text;
    return copy;
  };
  std::string flipped = bytes;
  flipped[at + 3] ^= 0x04;
  const std::string bad = write_copy(flipped, "flipped");
  try {
    StateFileReader r(bad);
    FAIL() << "a flipped bit was not noticed";
  } catch (const StateFileError& e) {
    EXPECT_EQ(e.kind(), StateFileError::Kind::kCorrupt);
    EXPECT_NE(std::string(e.what()).find("do not match its checksum"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  // An attribute edited in place through netCDF (a valid file, but not the one written).
  const std::string edited = write_copy(bytes, "edited");
  int nc = -1;
  ASSERT_EQ(nc_open(edited.c_str(), NC_WRITE, &nc), NC_NOERR);
  ASSERT_EQ(nc_put_att_text(nc, NC_GLOBAL, "engine", 6, "bodies"), NC_NOERR);
  ASSERT_EQ(nc_close(nc), NC_NOERR);
  EXPECT_THROW(StateFileReader r2(edited), StateFileError);
  for (const std::string& f : {path, bad, edited}) std::remove(f.c_str());
}
