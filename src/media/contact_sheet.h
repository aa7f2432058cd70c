// A contact sheet: captured frames in a grid, each with its label (the frame's time) printed under it
// in ImGui's built-in font (media/text_stamp.h), written as one PNG.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "assets/image.h"
#include "media/frame_sink.h"
#include "media/frame_worker.h"

namespace qs::media {

struct ContactSheetLayout {
  std::uint32_t frame_width = 0, frame_height = 0;
  std::size_t count = 0;
  int columns = 0, rows = 0;
  int scale = 1;                        // text scale: 1 up to 399 px wide frames, 2 from 400, ... at most 4
  int margin = 0;                       // around and between cells
  int cell_width = 0;                   // the frame's width, or the widest label's when that is wider
  int label_height = 0;                 // the strip under each frame
  std::uint64_t width = 0, height = 0;  // the whole sheet
};

// The grid for one frame of frame_width x frame_height per label, in `columns` columns (0: about
// square, ceil(sqrt(count)); more columns than frames: one row). A cell is as wide as the frame or its
// widest label; frames are centred in it. Contract: at least one label, frame sides >= 1.
ContactSheetLayout contact_sheet_layout(std::uint32_t frame_width, std::uint32_t frame_height,
                                        const std::vector<std::string>& labels, int columns);
// Whether the sheet is within kContactSheetMaxSide a side and kContactSheetMaxPixels (media/config.h).
bool contact_sheet_fits(const ContactSheetLayout& layout);
// A clip time as the label shows it: "t = 0.00 s", "t = 1.25 s", "t = 0.017 s" (two decimals unless more
// are needed, at most three).
std::string time_label(double seconds);

// The sheet itself: every cell's label drawn up front, frames placed as they arrive (any order).
class ContactSheet {
 public:
  ContactSheet(const ContactSheetLayout& layout, const std::vector<std::string>& labels);
  void place(std::size_t index, const assets::Image& frame);
  const assets::Image& image() const { return sheet_; }

 private:
  ContactSheetLayout layout_;
  assets::Image sheet_;
};

// The sheet as a capture's FrameSink: frames are placed on a worker thread; finish() writes the PNG
// atomically (media/png_encode.h, PngEncoding::kBestFilterLevel6).
class ContactSheetSink final : public FrameSink {
 public:
  ContactSheetSink(std::filesystem::path path, const ContactSheetLayout& layout,
                   const std::vector<std::string>& labels);
  void push(std::size_t index, assets::Image image) override;
  void finish() override;

 private:
  std::filesystem::path path_;
  ContactSheet sheet_;
  FrameWorker worker_;  // last: its thread uses the sheet, so it stops first
};

}  // namespace qs::media
