// RGB images and their files: binary PPM (P6) and PNG (8-bit RGB, zlib), written by
// record_frames and --screenshot and read back by the pixel tests.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ves::viewer {

// 8-bit RGB, rows from the top of the picture down.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // 3 * width * height bytes
  const std::uint8_t* pixel(int x, int y_from_top) const {
    return &rgb[3 * (static_cast<std::size_t>(y_from_top) * static_cast<std::size_t>(width) +
                     static_cast<std::size_t>(x))];
  }
};

// Builds an Image from glReadPixels(GL_RGB, GL_UNSIGNED_BYTE) data (rows bottom-up, packed).
Image image_from_bottom_up(int width, int height, const std::vector<std::uint8_t>& rgb_bottom_up);

// Writes by extension: ".png" or ".ppm". Throws std::invalid_argument (other extension, empty
// image) or std::runtime_error (cannot write the file), naming the path.
void write_image(const std::string& path, const Image& image);
void write_ppm(const std::string& path, const Image& image);
void write_png(const std::string& path, const Image& image);

// Reads a P6 PPM (maxval 255) or an 8-bit RGB/RGBA non-interlaced PNG (alpha dropped), by the
// file's magic bytes. Throws std::runtime_error naming the path and the problem.
Image read_image(const std::string& path);

// "DIR/frame_000042.png": the numbered record_frames file name for frame `index`.
std::string frame_file_name(const std::string& dir, std::uint64_t index, const std::string& ext);

}  // namespace ves::viewer
