#include "ply_check.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "aerobull/model_tools/model_tool_error.hpp"

// What assimp 5.2.5's PLY reader (Debian's libassimp5) does with a PLY file it accepts, each
// seen on a small file under valgrind, and what this check refuses for it:
// - It reserves each list's entries (8 bytes each) from the list's count before reading them,
//   and checks the count against nothing: the count 300000000 on an ASCII face line of a 3 KB
//   file asked for 2.4 GB (fuzz_mesh; test/fuzz/regressions/mesh/ply_list_count_oom.ply), a
//   binary uint count of 2^32 - 16 for 32 GB. Refused: an ASCII count beyond the values its
//   line holds or its type's range, a binary count whose entries do not fit in the file.
// - It reserves each element's instances from the header's count. Refused: more instances than
//   the data after the header can hold (see checkCountsAgainstFileSize), and more vertices or
//   faces than MeshLimits allows.
// - It allocates the vertex and face arrays once, with the count of the first vertex element and
//   of the first face or tristrips element; a second such element writes its instances past
//   their end: a heap overflow inside the uninstrumented library, which AddressSanitizer sees
//   late or never (regressions ply_second_vertex_element_heap_overflow.ply, ..._face_...).
//   Refused: a second one.
// - It reads a face's texcoord list of 6 to 8 values through the face's first 3 or 4 vertex
//   indices, past the end of a shorter index list, and through a null pointer without one
//   (SIGSEGV). Refused: a texcoord list that is not two values per corner, or without indices.
// - It counts an element it does not know (not vertex, face, tristrips, edge, material) as
//   empty, whatever its line says, so the data after it is read from the wrong lines. Refused
//   unless it is the last element.
// - It drops the property lines that follow a comment or obj_info line inside an element's
//   property lines. Refused.
// - It reads ASCII values in place (strtoul10, strtol10, fast_atoreal_move): a value that is not
//   a whole number of its type is read in part, and a line with fewer values than its
//   properties, or a last line without its line end, is read on into the previous line's
//   bytes (a last face "3 2 1 0" after "3 0 1 2345" read as 2 1 345). Refused: a line that does
//   not hold exactly its values, each whole, ending in \n.
// - Its line reader also ends a header line at \0, \r or \f, and splits words at spaces and
//   tabs only. Refused: control bytes in the header.
// - An end_header at the very end of the file, without a line end, is compared with the
//   previous line's bytes after it; when one is not a space the header never ends and the reader
//   never returns (fuzz_mesh, 20-minute run of 2026-12-20; regression
//   ply_end_header_at_end_of_file_hangs.ply). Refused.
// The header grammar itself (checked first) is there because the reader hangs on some malformed
// headers and frees memory it did not allocate on others (regressions ply_header_*, ply_element_*).

namespace aerobull::model_tools {

namespace {

// a PLY scalar type, with the names assimp 5.2.5 accepts (PlyParser.cpp, ParseDataType)
struct PlyType {
  const char* name;
  int bytes;
  bool integer;
  bool is_signed;
};

constexpr PlyType kTypes[] = {
    {"char", 1, true, true},     {"int8", 1, true, true},      {"uchar", 1, true, false},
    {"uint8", 1, true, false},   {"short", 2, true, true},     {"int16", 2, true, true},
    {"ushort", 2, true, false},  {"uint16", 2, true, false},   {"int", 4, true, true},
    {"int32", 4, true, true},    {"uint", 4, true, false},     {"uint32", 4, true, false},
    {"float", 4, false, true},   {"float32", 4, false, true},  {"double", 8, false, true},
    {"float64", 8, false, true}, {"double64", 8, false, true},
};

const PlyType* findType(const std::string& name) {
  for (const PlyType& t : kTypes) {
    if (name == t.name) return &t;
  }
  return nullptr;
}

std::string typeNames(bool integers_only) {
  std::string names;
  for (const PlyType& t : kTypes) {
    if (integers_only && !t.integer) continue;
    names += (names.empty() ? "" : ", ") + std::string(t.name);
  }
  return names;
}

// the largest count a list count of this integer type holds
std::uint64_t maxCount(const PlyType& t) {
  return (std::uint64_t{1} << (8 * t.bytes - (t.is_signed ? 1 : 0))) - 1;
}

struct PlyProperty {
  std::string name;
  const PlyType* type = nullptr;        // the value's, or a list's entries'
  const PlyType* count_type = nullptr;  // a list's count; null for a scalar
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  int line = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  bool ascii = true;
  bool big_endian = false;
  std::vector<PlyElement> elements;
  std::size_t data_offset = 0;  // the first byte after end_header's line
  int data_line = 0;            // its line number
};

// at most `max` bytes of `text` for a message, control bytes shown as '?': one line whatever
// the file holds
std::string excerpt(const std::string& text, std::size_t max) {
  std::string out = text.substr(0, max);
  for (char& c : out) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  }
  return out;
}

[[noreturn]] void refuse(const std::string& source, int line, const std::string& what) {
  throw InvalidModelError(source + ":" + std::to_string(line) + ": " + what);
}

[[noreturn]] void refuseInstance(const std::string& source, const PlyElement& e, std::uint64_t k,
                                 const std::string& what) {
  throw InvalidModelError(source + ": element " + excerpt(e.name, 40) + " instance " +
                          std::to_string(k) + " of " + std::to_string(e.count) + ": " + what);
}

// words as assimp splits them: at spaces and tabs only
std::vector<std::string> splitWords(const std::string& line) {
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

bool allDigits(const std::string& t) {
  return !t.empty() &&
         std::all_of(t.begin(), t.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

bool isKnownElement(const std::string& name) {
  return name == "vertex" || name == "face" || name == "tristrips" || name == "edge" ||
         name == "material";
}

// the header, in the grammar assimp reads as the PLY meaning: "ply", "format ascii|
// binary_little_endian|binary_big_endian 1.0", then comment, obj_info, "element NAME COUNT" and
// "property TYPE NAME" or "property list TYPE TYPE NAME" lines (a property after an element),
// then end_header
PlyHeader readHeader(const std::string& bytes, const std::string& source) {
  constexpr int kMaxHeaderLines = 10000;
  PlyHeader header;
  std::size_t pos = 0;
  int interrupting_line = 0;  // a comment or obj_info after the current element's line
  for (int n = 1; n <= kMaxHeaderLines && pos < bytes.size(); ++n) {
    const std::size_t end = bytes.find('\n', pos);
    std::string line = bytes.substr(pos, end == std::string::npos ? end : end - pos);
    pos = end == std::string::npos ? bytes.size() : end + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    for (unsigned char c : line) {
      if ((c < 0x20 && c != '\t') || c == 0x7f) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02x", c);
        refuse(source, n,
               "a PLY header line holds the control byte " + std::string(hex) +
                   " (allowed: text, spaces and tabs, ending in \\n or \\r\\n)");
      }
    }
    const std::vector<std::string> w = splitWords(line);
    const std::string keyword = w.empty() ? "" : w[0];
    const bool in_element = !header.elements.empty();
    bool ok = false;
    std::string allowed;
    if (n == 1) {
      ok = line == "ply";
      allowed = "ply";
    } else if (n == 2) {
      ok = w.size() == 3 && keyword == "format" && w[2] == "1.0" &&
           (w[1] == "ascii" || w[1] == "binary_little_endian" || w[1] == "binary_big_endian");
      header.ascii = ok && w[1] == "ascii";
      header.big_endian = ok && w[1] == "binary_big_endian";
      allowed = "format ascii|binary_little_endian|binary_big_endian 1.0";
    } else {
      allowed =
          "comment, obj_info, element NAME COUNT, property TYPE NAME, "
          "property list TYPE TYPE NAME, end_header";
      if (keyword == "comment" || keyword == "obj_info") {
        if (in_element && interrupting_line == 0) interrupting_line = n;
        ok = true;
      } else if (keyword == "element") {
        // at most 9 digits: a count below 10^9 (bounded by the data further down)
        ok = w.size() == 3 && allDigits(w[2]) && w[2].size() <= 9;
        if (ok) header.elements.push_back({w[1], std::stoull(w[2]), n, {}});
        interrupting_line = 0;
      } else if (keyword == "property") {
        ok = in_element && (w.size() == 3 || (w.size() == 5 && w[1] == "list"));
        if (ok && interrupting_line != 0) {
          refuse(source, interrupting_line,
                 "a comment or obj_info line between the property lines of element " +
                     excerpt(header.elements.back().name, 40) +
                     " (allowed: before the first element or after an element's last property; "
                     "assimp 5.2.5 drops the property lines after it)");
        }
        if (ok) {
          PlyProperty p;
          p.name = w.back();
          p.type = findType(w[w.size() - 2]);
          if (!p.type) {
            refuse(source, n,
                   "unknown PLY property type \"" + excerpt(w[w.size() - 2], 20) +
                       "\" (allowed: " + typeNames(false) + ")");
          }
          if (w.size() == 5) {
            p.count_type = findType(w[2]);
            if (!p.count_type || !p.count_type->integer) {
              refuse(source, n,
                     "list count type \"" + excerpt(w[2], 20) + "\" (allowed: " + typeNames(true) +
                         ")");
            }
          }
          header.elements.back().properties.push_back(p);
        }
      } else if (keyword == "end_header" && w.size() == 1 && in_element) {
        if (end == std::string::npos) {
          refuse(source, n,
                 "end_header ends the file without a line end (allowed: end_header and \\n; "
                 "assimp 5.2.5 reads on into the previous line's bytes and may never return)");
        }
        header.data_offset = pos;
        header.data_line = n + 1;
        return header;
      }
    }
    if (!ok) {
      refuse(source, n,
             "not a PLY header line: \"" + excerpt(line, 40) + "\" (allowed: " + allowed + ")");
    }
  }
  throw InvalidModelError(source + ": the PLY header has no end_header (allowed: at most " +
                          std::to_string(kMaxHeaderLines) + " header lines)");
}

// the last list property of a face element with this name (assimp takes the last one)
int lastList(const PlyElement& e, bool texcoord) {
  int found = -1;
  for (std::size_t j = 0; j < e.properties.size(); ++j) {
    const PlyProperty& p = e.properties[j];
    if (!p.count_type) continue;
    const bool is_texcoord = p.name == "texcoord";
    const bool is_index = p.name == "vertex_indices" || p.name == "vertex_index";
    if (texcoord ? is_texcoord : is_index) found = static_cast<int>(j);
  }
  return found;
}

// what elements assimp reads the way they are written, and how many instances the limits take
void checkElements(const PlyHeader& header, const std::string& source, const MeshLimits& limits) {
  bool seen_vertex = false, seen_faces = false;
  for (std::size_t i = 0; i < header.elements.size(); ++i) {
    const PlyElement& e = header.elements[i];
    const std::string declared =
        "element " + excerpt(e.name, 40) + " of " + std::to_string(e.count) + " instances";
    if (e.count > 0 && e.properties.empty()) {
      refuse(source, e.line, declared + " has no property (allowed: a property line after it)");
    }
    if (!isKnownElement(e.name) && e.count > 0 && i + 1 < header.elements.size()) {
      refuse(source, e.line,
             declared +
                 " before other elements: assimp 5.2.5 counts an element it does not know as "
                 "empty and reads the data after it from the wrong place (allowed: vertex, "
                 "face, tristrips, edge, material, or another name on the last element)");
    }
    if (e.name == "vertex") {
      if (seen_vertex) {
        refuse(source, e.line,
               "a second vertex element (allowed: one; assimp 5.2.5 writes its instances past "
               "the first one's array)");
      }
      seen_vertex = true;
      if (e.count > limits.max_vertices) {
        refuse(
            source, e.line,
            declared + " (allowed: at most " + std::to_string(limits.max_vertices) + " vertices)");
      }
    }
    if (e.name == "face" || e.name == "tristrips") {
      if (seen_faces) {
        refuse(source, e.line,
               "a second face or tristrips element (allowed: one of them; assimp 5.2.5 writes "
               "its faces past the first one's array)");
      }
      seen_faces = true;
      if (e.count > limits.max_triangles) {
        refuse(source, e.line,
               declared + " (allowed: at most " + std::to_string(limits.max_triangles) + " faces)");
      }
    }
    if (e.name == "face" && lastList(e, true) >= 0 && lastList(e, false) < 0) {
      refuse(source, e.line,
             "element face has a texcoord list but no vertex_indices list (allowed: "
             "vertex_indices with it; assimp 5.2.5 reads the texture coordinates through the "
             "vertex indices)");
    }
  }
}

// Every instance takes at least this many bytes: in ASCII a digit and a separator (space or line
// end) per property, a list counting as its count; in binary its scalars' and list counts' sizes.
// So a header cannot make assimp reserve more instances than the data after it can hold.
void checkCountsAgainstFileSize(const PlyHeader& header, const std::string& source,
                                std::size_t file_bytes) {
  const std::uint64_t data = file_bytes - header.data_offset;
  std::uint64_t needed = 0;  // by the elements before
  for (const PlyElement& e : header.elements) {
    std::uint64_t per = 0;
    for (const PlyProperty& p : e.properties) {
      per += header.ascii
                 ? 2u
                 : static_cast<std::uint64_t>((p.count_type ? p.count_type : p.type)->bytes);
    }
    if (e.count == 0 || per == 0) continue;
    const std::uint64_t left = data - needed, allowed = left / per;
    if (e.count > allowed) {
      refuse(source, e.line,
             "element " + excerpt(e.name, 40) + " of " + std::to_string(e.count) +
                 " instances of at least " + std::to_string(per) + " bytes each (" +
                 (header.ascii ? "ASCII: a digit and a separator per property"
                               : "binary: its properties' sizes") +
                 ") in the " + std::to_string(left) +
                 " bytes of data left after the header and the elements before (allowed: at "
                 "most " +
                 std::to_string(allowed) + " instances)");
    }
    needed += e.count * per;
  }
}

// a value as assimp parses it in place, consumed whole: an unsigned integer (strtoul10 reads
// digits only), a signed one (strtol10: a sign, then digits), or a real number
// (fast_atoreal_move: a dot must be followed by a digit, an exponent needs its digits)
bool wholeValue(const std::string& t, const PlyType& type) {
  std::size_t i = 0;
  const auto digits = [&] {
    const std::size_t start = i;
    while (i < t.size() && std::isdigit(static_cast<unsigned char>(t[i]))) ++i;
    return i > start;
  };
  if (type.integer) {
    if (type.is_signed && i < t.size() && (t[i] == '-' || t[i] == '+')) ++i;
    return digits() && i == t.size();
  }
  if (i < t.size() && (t[i] == '-' || t[i] == '+')) ++i;
  const bool whole = digits();
  if (i < t.size() && t[i] == '.') {
    ++i;
    if (!digits()) return false;
  } else if (!whole) {
    return false;
  }
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '-' || t[i] == '+')) ++i;
    if (!digits()) return false;
  }
  return i == t.size();
}

std::string valueName(const PlyType& type) {
  return type.integer ? (type.is_signed ? "an integer" : "an unsigned integer")
                      : "a decimal number";
}

// the ASCII data: one line per instance, ending in \n, holding exactly its values, each whole;
// a list's count within its type and the values its line holds
void checkAsciiData(const PlyHeader& header, const std::string& bytes, const std::string& source) {
  std::size_t pos = header.data_offset;
  int n = header.data_line;
  for (const PlyElement& e : header.elements) {
    const int index_list = e.name == "face" ? lastList(e, false) : -1;
    const int texcoord_list = e.name == "face" ? lastList(e, true) : -1;
    for (std::uint64_t k = 0; k < e.count; ++k, ++n) {
      const std::size_t end = bytes.find('\n', pos);
      if (end == std::string::npos) {
        refuse(source, n,
               "the line of element " + excerpt(e.name, 40) + " instance " + std::to_string(k) +
                   " has no line end (allowed: every element line ends in \\n)");
      }
      std::string line = bytes.substr(pos, end - pos);
      pos = end + 1;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      const std::vector<std::string> w = splitWords(line);
      std::size_t t = 0;
      std::uint64_t index_count = 0, texcoord_count = 0;
      const auto value = [&](const PlyType& type, const std::string& what) {
        if (t >= w.size()) {
          refuse(source, n,
                 "element " + excerpt(e.name, 40) + " line ends before its " + what +
                     " (allowed: a value per property, a list's count and its entries)");
        }
        if (!wholeValue(w[t], type)) {
          refuse(source, n,
                 "element " + excerpt(e.name, 40) + " " + what + " \"" + excerpt(w[t], 20) +
                     "\" (allowed: " + valueName(type) + ")");
        }
        return w[t++];
      };
      for (std::size_t j = 0; j < e.properties.size(); ++j) {
        const PlyProperty& p = e.properties[j];
        if (!p.count_type) {
          value(*p.type, "property " + excerpt(p.name, 40));
          continue;
        }
        std::string count_text = value(*p.count_type, "list " + excerpt(p.name, 40) + " count");
        if (count_text[0] == '+') count_text.erase(0, 1);
        const std::uint64_t max = maxCount(*p.count_type);
        if (count_text[0] == '-' || count_text.size() > 10 || std::stoull(count_text) > max) {
          refuse(source, n,
                 "element " + excerpt(e.name, 40) + " list " + excerpt(p.name, 40) + " count " +
                     excerpt(count_text, 20) + " (allowed: 0 to " + std::to_string(max) + " for " +
                     p.count_type->name + ")");
        }
        const std::uint64_t count = std::stoull(count_text), held = w.size() - t;
        if (count > held) {
          refuse(source, n,
                 "element " + excerpt(e.name, 40) + " list " + excerpt(p.name, 40) + " of " +
                     std::to_string(count) + " entries, its line holds " + std::to_string(held) +
                     " more values (allowed: at most " + std::to_string(held) + ")");
        }
        for (std::uint64_t m = 0; m < count; ++m)
          value(*p.type, "list " + excerpt(p.name, 40) + " entry");
        if (static_cast<int>(j) == index_list) index_count = count;
        if (static_cast<int>(j) == texcoord_list) texcoord_count = count;
      }
      if (t != w.size()) {
        refuse(source, n,
               "element " + excerpt(e.name, 40) + " line holds " + std::to_string(w.size()) +
                   " values (allowed: " + std::to_string(t) + ", its properties')");
      }
      if (texcoord_count != 0 && texcoord_count != 2 * index_count) {
        refuse(source, n,
               "face texcoord list of " + std::to_string(texcoord_count) + " values for " +
                   std::to_string(index_count) + " corners (allowed: 0 or " +
                   std::to_string(2 * index_count) + ", two per corner)");
      }
    }
  }
}

// the binary data: every instance inside the file, every list's count non-negative and its
// entries inside the file
void checkBinaryData(const PlyHeader& header, const std::string& bytes, const std::string& source) {
  std::size_t pos = header.data_offset;
  const auto read = [&](const PlyType& type) {
    std::uint64_t u = 0;
    for (int b = 0; b < type.bytes; ++b) {
      const int at = header.big_endian ? b : type.bytes - 1 - b;
      u = (u << 8) | static_cast<unsigned char>(bytes[pos + static_cast<std::size_t>(at)]);
    }
    pos += static_cast<std::size_t>(type.bytes);
    const std::uint64_t sign = std::uint64_t{1} << (8 * type.bytes - 1);
    return type.is_signed && (u & sign) ? -static_cast<std::int64_t>((sign << 1) - u)
                                        : static_cast<std::int64_t>(u);
  };
  for (const PlyElement& e : header.elements) {
    const int index_list = e.name == "face" ? lastList(e, false) : -1;
    const int texcoord_list = e.name == "face" ? lastList(e, true) : -1;
    for (std::uint64_t k = 0; k < e.count; ++k) {
      std::int64_t index_count = 0, texcoord_count = 0;
      for (std::size_t j = 0; j < e.properties.size(); ++j) {
        const PlyProperty& p = e.properties[j];
        const PlyType& first = p.count_type ? *p.count_type : *p.type;
        if (bytes.size() - pos < static_cast<std::size_t>(first.bytes)) {
          refuseInstance(source, e, k,
                         "the file ends in it (allowed: the data of every instance the header "
                         "declares)");
        }
        if (!p.count_type) {
          pos += static_cast<std::size_t>(first.bytes);
          continue;
        }
        const std::int64_t count = read(first);
        const std::uint64_t left = bytes.size() - pos;
        const std::uint64_t allowed = left / static_cast<std::uint64_t>(p.type->bytes);
        if (count < 0 || static_cast<std::uint64_t>(count) > allowed) {
          refuseInstance(source, e, k,
                         "list " + excerpt(p.name, 40) + " of " + std::to_string(count) +
                             " entries of " + std::to_string(p.type->bytes) + " bytes, " +
                             std::to_string(left) + " bytes left in the file (allowed: 0 to " +
                             std::to_string(allowed) + ")");
        }
        pos += static_cast<std::size_t>(count) * static_cast<std::size_t>(p.type->bytes);
        if (static_cast<int>(j) == index_list) index_count = count;
        if (static_cast<int>(j) == texcoord_list) texcoord_count = count;
      }
      if (texcoord_count != 0 && texcoord_count != 2 * index_count) {
        refuseInstance(source, e, k,
                       "face texcoord list of " + std::to_string(texcoord_count) + " values for " +
                           std::to_string(index_count) + " corners (allowed: 0 or " +
                           std::to_string(2 * index_count) + ", two per corner)");
      }
    }
  }
}

}  // namespace

void checkPlyBeforeAssimp(const std::string& source, const MeshLimits& limits) {
  std::string ext = std::filesystem::path(source).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".ply") return;
  // the caller has bounded the file's size (MeshLimits::max_file_bytes)
  std::ifstream in(source, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), {}};
  const PlyHeader header = readHeader(bytes, source);
  checkElements(header, source, limits);
  checkCountsAgainstFileSize(header, source, bytes.size());
  if (header.ascii) {
    checkAsciiData(header, bytes, source);
  } else {
    checkBinaryData(header, bytes, source);
  }
}

}  // namespace aerobull::model_tools
