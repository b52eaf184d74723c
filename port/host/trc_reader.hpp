// Host reader for TRC ("Track Row Column") marker files, as written by
// EVaRT/Cortex and read by OpenSim:
//   PathFileType <n> (X/Y/Z) <name>
//   DataRate CameraRate NumFrames NumMarkers Units OrigDataRate OrigDataStartFrame OrigNumFrames
//   <their values>
//   Frame# Time <marker name> ...        (names tab-separated, often with empty fields)
//          X1 Y1 Z1 X2 ...
//   <frame> <time> x y z ...             (tab-separated rows; missing = empty or NaN)
// Units mm, cm or m (converted to metres). LF or CRLF, stray spaces and
// trailing tabs are accepted; NumFrames may disagree with the rows present.
// Frames stream one row at a time: the file is never loaded whole.
#pragma once

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <istream>
#include <memory>
#include <string>
#include <vector>

#include "core/common/status.hpp"
#include "core/perception/marker_frame.hpp"

namespace namo::port::host {

struct TrcHeader {
  std::string pathFileType;  // the first line after "PathFileType", trimmed
  double dataRate = 0.0;     // [Hz]
  double cameraRate = 0.0;   // [Hz]
  long numFrames = 0;        // as declared; rows present may differ
  std::size_t numMarkers = 0;
  std::string units;         // as written, e.g. "mm"
  double metresPerUnit = 1.0;
  double origDataRate = 0.0;
  long origDataStartFrame = 0;
  long origNumFrames = 0;
  std::vector<std::string> markerNames;  // numMarkers entries
};

// Where and why the input is malformed. line and column are 1-based (column
// counts bytes); format() gives "FILE:LINE:COLUMN: message".
struct TrcError {
  std::string file;
  std::size_t line = 0;
  std::size_t column = 0;
  std::string message;
  [[nodiscard]] std::string format() const;
};

// A field of a line: [begin, end) byte offsets, spaces trimmed.
struct TrcField {
  std::size_t begin = 0;
  std::size_t end = 0;
  [[nodiscard]] bool empty() const { return begin == end; }
};

class TrcReader {
 public:
  // Opens a file and reads its header. kNotFound when it cannot be opened,
  // kParseError for a malformed header (see error()).
  [[nodiscard]] common::Status open(const std::string& path);
  // Reads from a stream the caller keeps alive (tests, the fuzzer); name
  // is used in error messages.
  [[nodiscard]] common::Status open(std::istream& stream, const std::string& name);

  [[nodiscard]] const TrcHeader& header() const { return m_header; }

  // The next data row as a frame: marker i of the header is entry i, in
  // metres, valid false where any coordinate is missing. kNotFound at the
  // end of the file, kParseError for a malformed row (error() has line and
  // column; the reader then stays failed).
  [[nodiscard]] common::Status next(perception::MarkerFrame* frame);

  [[nodiscard]] const TrcError& error() const { return m_error; }
  [[nodiscard]] std::size_t framesRead() const { return m_framesRead; }
  // Marker samples (one marker in one frame) that were missing.
  [[nodiscard]] std::size_t missingSamples() const { return m_missingSamples; }
  // Lines consumed so far (the line of the last frame returned).
  [[nodiscard]] std::size_t lineNumber() const { return m_line; }

 private:
  common::Status fail(std::size_t column, std::string message);
  common::Status failAtEnd(std::string message);  // the input ended early
  bool readLine();
  common::Status readHeader();

  std::unique_ptr<std::ifstream> m_file;
  std::istream* m_in = nullptr;
  std::string m_name;
  std::string m_text;  // current line, CR and BOM stripped
  std::size_t m_line = 0;
  TrcHeader m_header;
  TrcError m_error;
  bool m_failed = false;
  std::size_t m_framesRead = 0;
  std::size_t m_missingSamples = 0;
  std::vector<TrcField> m_fields;  // per-row scratch, reused
};

}  // namespace namo::port::host
