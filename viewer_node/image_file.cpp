// PPM and PNG files (see image_file.hpp). PNG: W3C PNG specification (2nd ed.), chunks IHDR,
// IDAT (zlib stream of filtered scanlines), IEND, each with a CRC-32; zlib does the deflate.
#include "image_file.hpp"

#include <zlib.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace ves::viewer {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  for (std::size_t i = 0; i < suffix.size(); ++i) {
    const char a = s[s.size() - suffix.size() + i];
    const char lower = (a >= 'A' && a <= 'Z') ? static_cast<char>(a - 'A' + 'a') : a;
    if (lower != suffix[i]) return false;
  }
  return true;
}

void check_image(const char* call, const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() !=
          3u * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height))
    throw std::invalid_argument(std::string(call) + ": cannot write '" + path + "': image is " +
                                std::to_string(image.width) + "x" + std::to_string(image.height) +
                                " with " + std::to_string(image.rgb.size()) +
                                " bytes (need 3 bytes per pixel, size >= 1x1)");
}

void write_file(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) throw std::runtime_error("ves::viewer::write_image: cannot open '" + path + "'");
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  if (std::fclose(f) != 0 || !ok)
    throw std::runtime_error("ves::viewer::write_image: cannot write '" + path + "'");
}

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  out.push_back(static_cast<std::uint8_t>(v >> 24));
  out.push_back(static_cast<std::uint8_t>(v >> 16));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
  out.push_back(static_cast<std::uint8_t>(v));
}

std::uint32_t get_u32(const std::uint8_t* p) {
  return (static_cast<std::uint32_t>(p[0]) << 24) | (static_cast<std::uint32_t>(p[1]) << 16) |
         (static_cast<std::uint32_t>(p[2]) << 8) | static_cast<std::uint32_t>(p[3]);
}

void put_chunk(std::vector<std::uint8_t>& out, const char type[4],
               const std::vector<std::uint8_t>& data) {
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t crc_start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  const uLong crc = crc32(0L, out.data() + crc_start, static_cast<uInt>(out.size() - crc_start));
  put_u32(out, static_cast<std::uint32_t>(crc));
}

[[noreturn]] void read_error(const std::string& path, const std::string& why) {
  throw std::runtime_error("ves::viewer::read_image: '" + path + "': " + why);
}

Image read_ppm_bytes(const std::string& path, const std::vector<std::uint8_t>& b) {
  // Header: "P6" whitespace width whitespace height whitespace maxval single-whitespace data;
  // '#' comments run to the end of the line.
  std::size_t pos = 2;
  auto next_int = [&]() -> long {
    while (pos < b.size()) {
      if (b[pos] == '#') {
        while (pos < b.size() && b[pos] != '\n') ++pos;
      } else if (b[pos] == ' ' || b[pos] == '\n' || b[pos] == '\r' || b[pos] == '\t') {
        ++pos;
      } else {
        break;
      }
    }
    long v = 0;
    int digits = 0;
    while (pos < b.size() && b[pos] >= '0' && b[pos] <= '9' && digits < 9) {
      v = v * 10 + (b[pos++] - '0');
      ++digits;
    }
    if (digits == 0) read_error(path, "bad PPM header");
    return v;
  };
  const long w = next_int(), h = next_int(), maxval = next_int();
  if (maxval != 255) read_error(path, "PPM maxval " + std::to_string(maxval) + " (need 255)");
  if (w <= 0 || h <= 0) read_error(path, "PPM size is not positive");
  ++pos;  // the single whitespace after maxval
  const std::size_t n = 3u * static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  if (b.size() < pos + n) read_error(path, "PPM data truncated");
  Image img;
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  img.rgb.assign(b.begin() + static_cast<long>(pos), b.begin() + static_cast<long>(pos + n));
  return img;
}

// PNG filter reconstruction (PNG spec. section 9): filter types 0-4 with Paeth predictor.
std::uint8_t paeth(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = p > a ? p - a : a - p, pb = p > b ? p - b : b - p, pc = p > c ? p - c : c - p;
  if (pa <= pb && pa <= pc) return static_cast<std::uint8_t>(a);
  if (pb <= pc) return static_cast<std::uint8_t>(b);
  return static_cast<std::uint8_t>(c);
}

Image read_png_bytes(const std::string& path, const std::vector<std::uint8_t>& b) {
  std::size_t pos = 8;
  std::vector<std::uint8_t> idat;
  std::uint32_t w = 0, h = 0;
  int channels = 0;
  while (pos + 12 <= b.size()) {
    const std::uint32_t len = get_u32(&b[pos]);
    if (pos + 12 + len > b.size()) read_error(path, "PNG chunk truncated");
    const std::string type(reinterpret_cast<const char*>(&b[pos + 4]), 4);
    const std::uint8_t* data = &b[pos + 8];
    if (type == "IHDR") {
      if (len < 13) read_error(path, "PNG IHDR too short");
      w = get_u32(data);
      h = get_u32(data + 4);
      const int depth = data[8], colour = data[9], interlace = data[12];
      if (depth != 8 || (colour != 2 && colour != 6) || interlace != 0)
        read_error(path, "only 8-bit RGB/RGBA non-interlaced PNG is supported");
      channels = colour == 2 ? 3 : 4;
    } else if (type == "IDAT") {
      idat.insert(idat.end(), data, data + len);
    } else if (type == "IEND") {
      break;
    }
    pos += 12 + len;
  }
  if (w == 0 || h == 0 || channels == 0) read_error(path, "PNG without a valid IHDR");
  const std::size_t stride = static_cast<std::size_t>(w) * static_cast<std::size_t>(channels);
  std::vector<std::uint8_t> raw((stride + 1) * h);
  uLongf raw_len = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &raw_len, idat.data(), static_cast<uLong>(idat.size())) != Z_OK ||
      raw_len != raw.size())
    read_error(path, "PNG image data does not inflate to the expected size");
  std::vector<std::uint8_t> cur(stride), prev(stride, 0);
  Image img;
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  img.rgb.resize(3u * w * h);
  for (std::uint32_t y = 0; y < h; ++y) {
    const std::uint8_t* line = &raw[y * (stride + 1)];
    const int filter = line[0];
    for (std::size_t i = 0; i < stride; ++i) {
      const int x = line[1 + i];
      const int a = i >= static_cast<std::size_t>(channels) ? cur[i - channels] : 0;
      const int up = prev[i];
      const int c = i >= static_cast<std::size_t>(channels) ? prev[i - channels] : 0;
      int v;
      switch (filter) {
        case 0:
          v = x;
          break;
        case 1:
          v = x + a;
          break;
        case 2:
          v = x + up;
          break;
        case 3:
          v = x + (a + up) / 2;
          break;
        case 4:
          v = x + paeth(a, up, c);
          break;
        default:
          read_error(path, "PNG filter type " + std::to_string(filter));
      }
      cur[i] = static_cast<std::uint8_t>(v & 0xff);
    }
    for (std::uint32_t x = 0; x < w; ++x)
      for (int k = 0; k < 3; ++k)
        img.rgb[3u * (y * w + x) + static_cast<unsigned>(k)] =
            cur[static_cast<std::size_t>(x) * static_cast<std::size_t>(channels) +
                static_cast<std::size_t>(k)];
    prev.swap(cur);
  }
  return img;
}

}  // namespace

Image image_from_bottom_up(int width, int height, const std::vector<std::uint8_t>& rgb_bottom_up) {
  Image img;
  img.width = width;
  img.height = height;
  const std::size_t row = 3u * static_cast<std::size_t>(width);
  img.rgb.resize(row * static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y)
    std::memcpy(&img.rgb[static_cast<std::size_t>(y) * row],
                &rgb_bottom_up[static_cast<std::size_t>(height - 1 - y) * row], row);
  return img;
}

void write_ppm(const std::string& path, const Image& image) {
  check_image("ves::viewer::write_ppm", path, image);
  const std::string header =
      "P6\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n255\n";
  std::vector<std::uint8_t> bytes(header.begin(), header.end());
  bytes.insert(bytes.end(), image.rgb.begin(), image.rgb.end());
  write_file(path, bytes);
}

void write_png(const std::string& path, const Image& image) {
  check_image("ves::viewer::write_png", path, image);
  const auto w = static_cast<std::uint32_t>(image.width);
  const auto h = static_cast<std::uint32_t>(image.height);
  // Scanlines with filter "Sub" (1): cheap and compresses flat HUD areas well.
  const std::size_t stride = 3u * w;
  std::vector<std::uint8_t> raw((stride + 1) * h);
  for (std::uint32_t y = 0; y < h; ++y) {
    std::uint8_t* out = &raw[y * (stride + 1)];
    const std::uint8_t* in = &image.rgb[y * stride];
    out[0] = 1;
    for (std::size_t i = 0; i < stride; ++i)
      out[1 + i] = static_cast<std::uint8_t>(in[i] - (i >= 3 ? in[i - 3] : 0));
  }
  uLongf zlen = compressBound(static_cast<uLong>(raw.size()));
  std::vector<std::uint8_t> z(zlen);
  if (compress2(z.data(), &zlen, raw.data(), static_cast<uLong>(raw.size()), 6) != Z_OK)
    throw std::runtime_error("ves::viewer::write_png: zlib failed for '" + path + "'");
  z.resize(zlen);

  static const std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> bytes(signature, signature + 8);
  std::vector<std::uint8_t> ihdr;
  put_u32(ihdr, w);
  put_u32(ihdr, h);
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});  // 8 bit, RGB, deflate, adaptive filters, no interlace
  put_chunk(bytes, "IHDR", ihdr);
  put_chunk(bytes, "IDAT", z);
  put_chunk(bytes, "IEND", {});
  write_file(path, bytes);
}

void write_image(const std::string& path, const Image& image) {
  if (ends_with(path, ".png")) return write_png(path, image);
  if (ends_with(path, ".ppm")) return write_ppm(path, image);
  throw std::invalid_argument("ves::viewer::write_image: '" + path +
                              "' has neither the extension .png nor .ppm");
}

Image read_image(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) read_error(path, "cannot open");
  const std::vector<std::uint8_t> b((std::istreambuf_iterator<char>(in)),
                                    std::istreambuf_iterator<char>());
  if (b.size() >= 8 && b[0] == 0x89 && b[1] == 'P' && b[2] == 'N' && b[3] == 'G')
    return read_png_bytes(path, b);
  if (b.size() >= 2 && b[0] == 'P' && b[1] == '6') return read_ppm_bytes(path, b);
  read_error(path, "neither a PNG nor a binary PPM (P6) file");
}

std::string frame_file_name(const std::string& dir, std::uint64_t index, const std::string& ext) {
  char name[64];
  std::snprintf(name, sizeof name, "frame_%06llu.%s", static_cast<unsigned long long>(index),
                ext.c_str());
  return dir.empty() ? std::string(name) : dir + "/" + name;
}

}  // namespace ves::viewer
