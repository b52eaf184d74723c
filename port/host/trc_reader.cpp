#include "port/host/trc_reader.hpp"

#include <charconv>
#include <cmath>
#include <cstring>
#include <utility>

#include "core/common/limits.hpp"

namespace namo::port::host {

namespace {

using common::Status;

using Field = TrcField;

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }

// Splits on runs of spaces and tabs (header lines).
void splitWhitespace(const std::string& s, std::vector<Field>* fields) {
  std::vector<Field>& out = *fields;
  out.clear();
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && isSpace(s[i])) ++i;
    if (i == s.size()) break;
    const std::size_t b = i;
    while (i < s.size() && !isSpace(s[i])) ++i;
    out.push_back({b, i});
  }
}

std::vector<Field> splitWhitespace(const std::string& s) {
  std::vector<Field> out;
  splitWhitespace(s, &out);
  return out;
}

// Splits on single tabs, keeping empty fields, trimming spaces in each.
void splitTabs(const std::string& s, std::vector<Field>* out) {
  out->clear();
  std::size_t b = 0;
  for (std::size_t i = 0; i <= s.size(); ++i) {
    if (i == s.size() || s[i] == '\t') {
      Field f{b, i};
      while (f.begin < f.end && s[f.begin] == ' ') ++f.begin;
      while (f.end > f.begin && s[f.end - 1] == ' ') --f.end;
      out->push_back(f);
      b = i + 1;
    }
  }
}

bool equalsIgnoreCase(const char* a, std::size_t n, const char* b) {
  if (std::strlen(b) != n) return false;
  for (std::size_t i = 0; i < n; ++i) {
    char x = a[i];
    char y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

bool isNanToken(const char* p, std::size_t n) {
  if (n > 0 && (p[0] == '-' || p[0] == '+')) {
    ++p;
    --n;
  }
  return equalsIgnoreCase(p, n, "nan");
}

// Strict finite decimal number filling the whole field.
bool parseDouble(const char* p, std::size_t n, double* out) {
  if (n > 1 && p[0] == '+' && p[1] != '-' && p[1] != '+') {
    ++p;
    --n;
  }
  if (n == 0) return false;
  // from_chars also accepts "inf"/"nan": only digits, sign, dot, exponent here.
  for (std::size_t i = 0; i < n; ++i) {
    const char c = p[i];
    if (!((c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E')) return false;
  }
  double v = 0.0;
  const auto r = std::from_chars(p, p + n, v);
  if (r.ec != std::errc() || r.ptr != p + n || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

bool parseLong(const char* p, std::size_t n, long* out) {
  if (n > 1 && p[0] == '+') {
    ++p;
    --n;
  }
  long v = 0;
  const auto r = std::from_chars(p, p + n, v);
  if (n == 0 || r.ec != std::errc() || r.ptr != p + n) return false;
  *out = v;
  return true;
}

std::string quoted(const std::string& s, const Field& f) {
  std::string t = s.substr(f.begin, f.end - f.begin);
  if (t.size() > 40) t = t.substr(0, 40) + "...";
  std::string out = "'";
  for (const char c : t) out += (c >= 32 && c < 127) ? c : '?';
  return out + "'";
}

}  // namespace

std::string TrcError::format() const {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message;
}

Status TrcReader::fail(std::size_t column, std::string message) {
  m_failed = true;
  m_error.file = m_name;
  m_error.line = m_line;
  m_error.column = column;
  m_error.message = std::move(message);
  return Status::kParseError;
}

Status TrcReader::failAtEnd(std::string message) {
  ++m_line;  // the line that should have been there
  return fail(1, std::move(message));
}

bool TrcReader::readLine() {
  if (!std::getline(*m_in, m_text)) return false;
  ++m_line;
  if (!m_text.empty() && m_text.back() == '\r') m_text.pop_back();
  if (m_line == 1 && m_text.size() >= 3 && static_cast<unsigned char>(m_text[0]) == 0xEF &&
      static_cast<unsigned char>(m_text[1]) == 0xBB && static_cast<unsigned char>(m_text[2]) == 0xBF) {
    m_text.erase(0, 3);
  }
  return true;
}

Status TrcReader::open(const std::string& path) {
  m_file = std::make_unique<std::ifstream>(path, std::ios::binary);
  m_name = path;
  if (!*m_file) {
    m_line = 0;
    (void)fail(0, "cannot open file");
    return Status::kNotFound;
  }
  return open(*m_file, path);
}

Status TrcReader::open(std::istream& stream, const std::string& name) {
  m_in = &stream;
  m_name = name;
  m_line = 0;
  m_header = TrcHeader{};
  m_error = TrcError{};
  m_failed = false;
  m_framesRead = 0;
  m_missingSamples = 0;
  return readHeader();
}

Status TrcReader::readHeader() {
  // Line 1: PathFileType.
  if (!readLine()) return failAtEnd("empty file: expected 'PathFileType'");
  static constexpr char kPft[] = "PathFileType";
  if (m_text.compare(0, sizeof kPft - 1, kPft) != 0) return fail(1, "expected 'PathFileType' at the start of a TRC file");
  {
    std::size_t b = sizeof kPft - 1;
    while (b < m_text.size() && isSpace(m_text[b])) ++b;
    std::size_t e = m_text.size();
    while (e > b && isSpace(m_text[e - 1])) --e;
    m_header.pathFileType = m_text.substr(b, e - b);
  }

  // Lines 2 and 3: keys and values.
  if (!readLine()) return failAtEnd("missing header keys line (DataRate CameraRate ...)");
  const std::string keyLine = m_text;
  const std::vector<Field> keys = splitWhitespace(keyLine);
  if (keys.empty()) return fail(1, "missing header keys line (DataRate CameraRate ...)");
  if (!readLine()) return failAtEnd("missing header values line");
  const std::vector<Field> values = splitWhitespace(m_text);
  if (values.size() != keys.size()) {
    const std::size_t col = values.size() > keys.size() ? values[keys.size()].begin + 1 : m_text.size() + 1;
    return fail(col, std::to_string(keys.size()) + " header keys but " + std::to_string(values.size()) + " values");
  }
  bool haveRate = false, haveMarkers = false, haveUnits = false;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::string key = keyLine.substr(keys[i].begin, keys[i].end - keys[i].begin);
    const Field& v = values[i];
    const char* p = m_text.data() + v.begin;
    const std::size_t n = v.end - v.begin;
    const std::size_t col = v.begin + 1;
    double d = 0.0;
    long l = 0;
    auto needDouble = [&](double* out) {
      if (!parseDouble(p, n, &d) || d < 0.0) return false;
      *out = d;
      return true;
    };
    auto needLong = [&](long* out) {
      if (!parseLong(p, n, &l)) {
        // Some writers print counts as "238.0".
        if (!parseDouble(p, n, &d) || d != std::floor(d) || std::fabs(d) > 1e15) return false;
        l = static_cast<long>(d);
      }
      *out = l;
      return true;
    };
    if (key == "DataRate") {
      if (!needDouble(&m_header.dataRate)) return fail(col, "DataRate: expected a number, found " + quoted(m_text, v));
      haveRate = true;
    } else if (key == "CameraRate") {
      if (!needDouble(&m_header.cameraRate)) return fail(col, "CameraRate: expected a number, found " + quoted(m_text, v));
    } else if (key == "OrigDataRate") {
      if (!needDouble(&m_header.origDataRate)) return fail(col, "OrigDataRate: expected a number, found " + quoted(m_text, v));
    } else if (key == "NumFrames") {
      if (!needLong(&m_header.numFrames)) return fail(col, "NumFrames: expected an integer, found " + quoted(m_text, v));
    } else if (key == "OrigDataStartFrame") {
      if (!needLong(&m_header.origDataStartFrame)) {
        return fail(col, "OrigDataStartFrame: expected an integer, found " + quoted(m_text, v));
      }
    } else if (key == "OrigNumFrames") {
      if (!needLong(&m_header.origNumFrames)) return fail(col, "OrigNumFrames: expected an integer, found " + quoted(m_text, v));
    } else if (key == "NumMarkers") {
      long count = 0;
      if (!needLong(&count) || count < 1) return fail(col, "NumMarkers: expected a positive integer, found " + quoted(m_text, v));
      if (static_cast<unsigned long>(count) > limits::kMaxMarkersPerFrame) {
        return fail(col, "NumMarkers " + std::to_string(count) + " exceeds the capacity of " +
                             std::to_string(limits::kMaxMarkersPerFrame) + " markers per frame");
      }
      m_header.numMarkers = static_cast<std::size_t>(count);
      haveMarkers = true;
    } else if (key == "Units") {
      m_header.units = m_text.substr(v.begin, n);
      if (equalsIgnoreCase(p, n, "mm")) {
        m_header.metresPerUnit = 0.001;
      } else if (equalsIgnoreCase(p, n, "cm")) {
        m_header.metresPerUnit = 0.01;
      } else if (equalsIgnoreCase(p, n, "m")) {
        m_header.metresPerUnit = 1.0;
      } else {
        return fail(col, "Units: expected mm, cm or m, found " + quoted(m_text, v));
      }
      haveUnits = true;
    }
    // Other keys: ignored (writers add their own).
  }
  if (!haveRate || !haveMarkers || !haveUnits) {
    m_line -= 1;  // the keys line is where they should be
    return fail(1, std::string("header lacks ") + (!haveRate ? "DataRate" : !haveMarkers ? "NumMarkers" : "Units"));
  }
  if (!(m_header.dataRate > 0.0)) {
    return fail(1, "DataRate must be positive");
  }

  // Line 4: Frame# Time and the marker names.
  if (!readLine()) return failAtEnd("missing marker name line (Frame# Time ...)");
  std::vector<Field> fields;
  if (m_text.find('\t') != std::string::npos) {
    splitTabs(m_text, &fields);
  } else {
    fields = splitWhitespace(m_text);
  }
  std::vector<Field> names;
  for (const Field& f : fields) {
    if (!f.empty()) names.push_back(f);
  }
  if (names.size() < 2 || !equalsIgnoreCase(m_text.data() + names[0].begin, names[0].end - names[0].begin, "Frame#")) {
    return fail(names.empty() ? 1 : names[0].begin + 1, "expected 'Frame#' to start the marker name line");
  }
  if (!equalsIgnoreCase(m_text.data() + names[1].begin, names[1].end - names[1].begin, "Time")) {
    return fail(names[1].begin + 1, "expected 'Time' after 'Frame#'");
  }
  if (names.size() - 2 != m_header.numMarkers) {
    return fail(m_text.size() + 1, "found " + std::to_string(names.size() - 2) + " marker names but NumMarkers is " +
                                       std::to_string(m_header.numMarkers));
  }
  for (std::size_t i = 2; i < names.size(); ++i) {
    m_header.markerNames.push_back(m_text.substr(names[i].begin, names[i].end - names[i].begin));
  }

  // Line 5: X1 Y1 Z1 ... (checked for its count only).
  if (!readLine()) return failAtEnd("missing coordinate label line (X1 Y1 Z1 ...)");
  const std::vector<Field> labels = splitWhitespace(m_text);
  if (labels.size() != 3 * m_header.numMarkers) {
    return fail(labels.empty() ? 1 : labels.back().end + 1,
                "expected " + std::to_string(3 * m_header.numMarkers) + " coordinate labels (X1 Y1 Z1 ...), found " +
                    std::to_string(labels.size()));
  }
  for (const Field& f : labels) {
    const char c = m_text[f.begin];
    if (c != 'X' && c != 'Y' && c != 'Z' && c != 'x' && c != 'y' && c != 'z') {
      return fail(f.begin + 1, "expected a coordinate label like X1, found " + quoted(m_text, f));
    }
  }
  return Status::kOk;
}

Status TrcReader::next(perception::MarkerFrame* frame) {
  if (m_failed) return Status::kParseError;
  if (m_in == nullptr || frame == nullptr) return Status::kInvalidArgument;
  std::vector<Field>& fields = m_fields;
  for (;;) {
    if (!readLine()) return Status::kNotFound;
    bool blank = true;
    for (const char c : m_text) blank = blank && isSpace(c);
    if (!blank) break;
  }
  if (m_text.find('\t') != std::string::npos) {
    splitTabs(m_text, &fields);
  } else {
    splitWhitespace(m_text, &fields);  // space-separated writers
  }
  const std::size_t m = m_header.numMarkers;
  const std::size_t expected = 2 + 3 * m;
  if (fields.size() < expected) {
    return fail(m_text.size() + 1, "row has " + std::to_string(fields.size()) + " fields, expected " +
                                       std::to_string(expected) + " (Frame#, Time, 3 per marker)");
  }
  for (std::size_t i = expected; i < fields.size(); ++i) {
    if (!fields[i].empty()) return fail(fields[i].begin + 1, "unexpected field after the last marker: " + quoted(m_text, fields[i]));
  }
  const char* s = m_text.data();
  long frameNumber = 0;
  if (!parseLong(s + fields[0].begin, fields[0].end - fields[0].begin, &frameNumber)) {
    double d = 0.0;
    if (!parseDouble(s + fields[0].begin, fields[0].end - fields[0].begin, &d) || d != std::floor(d) ||
        std::fabs(d) > 1e15) {
      return fail(fields[0].begin + 1, "Frame#: expected an integer, found " + quoted(m_text, fields[0]));
    }
    frameNumber = static_cast<long>(d);
  }
  double time = 0.0;
  if (!parseDouble(s + fields[1].begin, fields[1].end - fields[1].begin, &time)) {
    return fail(fields[1].begin + 1, "Time: expected a finite number, found " + quoted(m_text, fields[1]));
  }
  frame->frameNumber = frameNumber;
  frame->time = time;
  frame->count = m;
  const double scale = m_header.metresPerUnit;
  for (std::size_t k = 0; k < m; ++k) {
    double xyz[3] = {0.0, 0.0, 0.0};
    bool present = true;
    for (std::size_t a = 0; a < 3; ++a) {
      const Field& f = fields[2 + 3 * k + a];
      const char* p = s + f.begin;
      const std::size_t n = f.end - f.begin;
      if (n == 0 || isNanToken(p, n)) {
        present = false;
        continue;
      }
      if (!parseDouble(p, n, &xyz[a])) {
        return fail(f.begin + 1, "marker " + m_header.markerNames[k] + " " + std::string(1, "XYZ"[a]) +
                                     ": expected a number, empty or NaN, found " + quoted(m_text, f));
      }
    }
    frame->valid[k] = present;
    if (present) {
      frame->markers[k] = perception::Marker{xyz[0] * scale, xyz[1] * scale, xyz[2] * scale};
    } else {
      frame->markers[k] = perception::Marker{};
      ++m_missingSamples;
    }
  }
  for (std::size_t k = m; k < limits::kMaxMarkersPerFrame; ++k) frame->valid[k] = false;
  ++m_framesRead;
  return Status::kOk;
}

}  // namespace namo::port::host
