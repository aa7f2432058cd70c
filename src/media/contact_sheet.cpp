// The contact sheet's layout, labels and PNG (see contact_sheet.h).
#include "media/contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "media/config.h"
#include "media/png_encode.h"
#include "media/text_stamp.h"

namespace qs::media {

namespace {
constexpr Rgba kBackground = {28, 28, 32, 255};
constexpr Rgba kLabelColour = {235, 235, 235, 255};

RgbaView view(assets::Image& image) {
  return {image.rgba, int(image.width), int(image.height)};
}
}  // namespace

ContactSheetLayout contact_sheet_layout(std::uint32_t frame_width, std::uint32_t frame_height,
                                        const std::vector<std::string>& labels, int columns) {
  const std::size_t count = labels.size();
  if (count == 0 || frame_width == 0 || frame_height == 0)
    throw std::invalid_argument("contact_sheet_layout: no frames");
  ContactSheetLayout l;
  l.frame_width = frame_width;
  l.frame_height = frame_height;
  l.count = count;
  const auto square = int(std::ceil(std::sqrt(double(count))));
  l.columns = columns <= 0 ? square : int(std::min<std::size_t>(std::size_t(columns), count));
  l.rows = int((count + std::size_t(l.columns) - 1) / std::size_t(l.columns));
  l.scale = std::clamp(int(frame_width / 400) + 1, 1, 4);
  l.margin = 4 * l.scale;
  l.cell_width = int(std::min<std::uint32_t>(frame_width, 1 << 20));
  for (const std::string& label : labels)
    l.cell_width = std::max(l.cell_width, text_width(label, l.scale) + 2 * l.scale);
  l.label_height = text_height(l.scale) + 4 * l.scale;
  l.width = std::uint64_t(l.columns) * std::uint64_t(l.cell_width) +
            std::uint64_t(l.columns + 1) * std::uint64_t(l.margin);
  l.height = std::uint64_t(l.rows) * (frame_height + std::uint64_t(l.label_height)) +
             std::uint64_t(l.rows + 1) * std::uint64_t(l.margin);
  return l;
}

bool contact_sheet_fits(const ContactSheetLayout& l) {
  return l.width <= kContactSheetMaxSide && l.height <= kContactSheetMaxSide &&
         l.width * l.height <= kContactSheetMaxPixels;
}

std::string time_label(double seconds) {
  char buf[48];
  const double centi = seconds * 100.0;
  const bool two = std::fabs(centi - std::round(centi)) < 1e-6 * std::max(1.0, std::fabs(centi));
  std::snprintf(buf, sizeof buf, two ? "t = %.2f s" : "t = %.3f s", seconds);
  return buf;
}

ContactSheet::ContactSheet(const ContactSheetLayout& layout, const std::vector<std::string>& labels)
    : layout_(layout) {
  if (!contact_sheet_fits(layout) || labels.size() != layout.count)
    throw std::invalid_argument("ContactSheet: the layout is too large or the labels do not match it");
  sheet_.width = std::uint32_t(layout.width);
  sheet_.height = std::uint32_t(layout.height);
  sheet_.rgba.resize(std::size_t(layout.width * layout.height * 4));
  fill_rect(view(sheet_), 0, 0, int(layout.width), int(layout.height), kBackground);
  const int th = text_height(layout.scale);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const int col = int(i % std::size_t(layout.columns)), row = int(i / std::size_t(layout.columns));
    const int x = layout.margin + col * (layout.cell_width + layout.margin);
    const int y = layout.margin + row * (int(layout.frame_height) + layout.label_height + layout.margin) +
                  int(layout.frame_height) + (layout.label_height - th) / 2;
    draw_text(view(sheet_), x + (layout.cell_width - text_width(labels[i], layout.scale)) / 2, y, labels[i],
              layout.scale, kLabelColour);
  }
}

void ContactSheet::place(std::size_t index, const assets::Image& frame) {
  if (index >= layout_.count || frame.width != layout_.frame_width || frame.height != layout_.frame_height)
    throw std::invalid_argument("ContactSheet::place: frame " + std::to_string(index) +
                                " does not fit the sheet");
  const std::size_t col = index % std::size_t(layout_.columns), row = index / std::size_t(layout_.columns);
  const std::size_t x = std::size_t(layout_.margin) + col * std::size_t(layout_.cell_width + layout_.margin) +
                        (std::size_t(layout_.cell_width) - layout_.frame_width) / 2;
  const std::size_t y = std::size_t(layout_.margin) +
                        row * (layout_.frame_height + std::size_t(layout_.label_height + layout_.margin));
  const std::size_t row_bytes = std::size_t(frame.width) * 4;
  for (std::size_t fy = 0; fy < frame.height; ++fy)
    std::copy_n(&frame.rgba[fy * row_bytes], row_bytes, &sheet_.rgba[((y + fy) * sheet_.width + x) * 4]);
}

ContactSheetSink::ContactSheetSink(std::filesystem::path path, const ContactSheetLayout& layout,
                                   const std::vector<std::string>& labels)
    : path_(std::move(path)),
      sheet_(layout, labels),
      worker_([this](std::size_t index, assets::Image& image) { sheet_.place(index, image); },
              kVideoQueueDepth) {}

void ContactSheetSink::push(std::size_t index, assets::Image image) {
  worker_.push(index, std::move(image));
}

void ContactSheetSink::finish() {
  worker_.finish();
  save_frame_png(path_, sheet_.image(), PngEncoding::kBestFilterLevel6);
}

}  // namespace qs::media
