// SPDX-FileCopyrightText: Copyright (c) 2026 SpectralWatermark developers
// SPDX-License-Identifier: BSD-3-Clause
#include "swmPLYCheck.h"

#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

namespace swm
{
namespace bridge
{

namespace
{

/// Bytes of a PLY scalar type; 0 for an unknown name.
int scalarSize(const std::string& type)
{
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8")
  {
    return 1;
  }
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16")
  {
    return 2;
  }
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" ||
    type == "float32")
  {
    return 4;
  }
  if (type == "double" || type == "float64")
  {
    return 8;
  }
  return 0;
}

/// Whether a PLY scalar type is a signed integer type.
bool isSignedInteger(const std::string& type)
{
  return type == "char" || type == "int8" || type == "short" || type == "int16" || type == "int" ||
    type == "int32";
}

/// Whether a PLY scalar type is a floating-point type.
bool isFloating(const std::string& type)
{
  return type == "float" || type == "float32" || type == "double" || type == "float64";
}

struct Property
{
  std::string name;
  int size = 0;             // of the value, or of each list entry
  int countSize = 0;        // of a list's count; 0 for a scalar
  bool signedEntry = false; // a signed integer value or entry
  bool floatEntry = false;  // a floating-point value or entry
};

struct Element
{
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

/// What the header says: the format and the elements, in order.
struct Layout
{
  std::string format;
  std::vector<Element> elements;
};

/// vtkPLYReader takes the face element's vertex_indices (or vertex_index) list as point ids and
/// does not check them: one outside the vertices reads memory it does not own.
bool isVertexIndexList(const Element& element, const Property& property)
{
  return element.name == "face" && property.countSize > 0 &&
    (property.name == "vertex_indices" || property.name == "vertex_index");
}

/// vtkPLYReader frees memory it does not own when the face element has no vertex index list.
bool facesHaveVertexIndices(const Layout& layout, std::string& error)
{
  for (const Element& element : layout.elements)
  {
    bool found = false;
    for (const Property& property : element.properties)
    {
      found = found || isVertexIndexList(element, property);
    }
    if (element.name == "face" && !found)
    {
      error = "its face element has no vertex_indices (or vertex_index) list";
      return false;
    }
  }
  return true;
}

/// The number of vertices the header announces.
std::uint64_t vertexCount(const Layout& layout)
{
  for (const Element& element : layout.elements)
  {
    if (element.name == "vertex")
    {
      return element.count;
    }
  }
  return 0;
}

/// The error for a vertex index outside the vertices, or for a non-integral one.
std::string badIndexError(const Element& element, std::uint64_t item, std::uint64_t vertices)
{
  return "face " + std::to_string(item) + " of " + std::to_string(element.count) +
    " names a vertex outside the " + std::to_string(vertices) + " vertices";
}

/// A `property` line's sizes; false with `error` set for an unknown type.
bool readProperty(
  std::istringstream& words, const std::string& line, Property& property, std::string& error)
{
  std::string type;
  words >> type;
  if (type == "list")
  {
    std::string countType;
    words >> countType >> type;
    property.countSize = scalarSize(countType);
    property.size = scalarSize(type);
    if (property.countSize == 0 || property.countSize == 8)
    {
      property.size = 0; // a count must be an integer type
    }
  }
  else
  {
    property.size = scalarSize(type);
  }
  property.signedEntry = isSignedInteger(type);
  property.floatEntry = isFloating(type);
  words >> property.name;
  if (property.size == 0)
  {
    error = "the header line '" + line + "' has an unknown type";
    return false;
  }
  return true;
}

/// The number of whitespace-separated words of a header line.
size_t wordCount(const std::string& line)
{
  std::istringstream words(line);
  size_t count = 0;
  for (std::string word; words >> word;)
  {
    ++count;
  }
  return count;
}

/// Whether `word` is a plain decimal count, as the PLY header writes one.
bool isCount(const std::string& word)
{
  return !word.empty() && word.size() <= 15 &&
    word.find_first_not_of("0123456789") == std::string::npos;
}

/// vtkPLYReader's header parser reads outside its structures on much that is not PLY's grammar
/// (found by FuzzPLYCheck), so the header is held to it: the line shapes, an element's count,
/// one word count per line kind.
bool checkHeaderLine(const std::string& keyword, const std::string& line, std::string& error)
{
  const size_t words = wordCount(line);
  bool valid = true;
  if (keyword == "format")
  {
    // vtkPLYReader leaks the header it has read when the format is unknown.
    std::istringstream parts(line);
    std::string format, name;
    parts >> format >> name;
    valid = words == 3 &&
      (name == "ascii" || name == "binary_little_endian" || name == "binary_big_endian");
  }
  else if (keyword == "element")
  {
    std::istringstream parts(line);
    std::string element, name, count;
    parts >> element >> name >> count;
    valid = words == 3 && isCount(count);
  }
  else if (keyword == "property")
  {
    std::istringstream parts(line);
    std::string property, type;
    parts >> property >> type;
    valid = words == (type == "list" ? 5u : 3u);
  }
  else if (keyword != "comment" && keyword != "obj_info" && !(keyword == "ply" && words == 1))
  {
    valid = false;
  }
  if (!valid)
  {
    error = "the header line '" + line.substr(0, 40) + "' is not a PLY header line";
  }
  return valid;
}

/// vtkPLYReader reads the vertex and face elements and skips no other, so one before them
/// shifts what it reads (found by FuzzPLYCheck): non-empty elements come as vertex, then face,
/// then any others.
bool checkElementOrder(const Layout& layout, std::string& error)
{
  std::size_t next = 0; // 0: vertex expected, 1: face or others, 2: others only
  for (const Element& element : layout.elements)
  {
    if (element.count == 0)
    {
      continue;
    }
    const bool vertex = element.name == "vertex";
    const bool face = element.name == "face";
    if ((next == 0 && !vertex) || (next > 0 && vertex) || (next == 2 && face))
    {
      error = "its element " + element.name + " comes out of order: vtkPLYReader needs the " +
        "vertex element first, then the face element, then any others";
      return false;
    }
    next = vertex ? 1 : 2;
  }
  return true;
}

/// Every element has properties and a name of its own, and the vertices have x, y and z.
bool checkElements(const Layout& layout, std::string& error)
{
  bool vertexHasCoordinates = false;
  for (size_t e = 0; e < layout.elements.size(); ++e)
  {
    const Element& element = layout.elements[e];
    if (element.properties.empty())
    {
      error = "its element " + element.name + " has no properties";
      return false;
    }
    for (size_t other = 0; other < e; ++other)
    {
      if (layout.elements[other].name == element.name)
      {
        error = "it has two elements named " + element.name;
        return false;
      }
    }
    bool x = false, y = false, z = false;
    for (size_t p = 0; p < element.properties.size(); ++p)
    {
      const Property& property = element.properties[p];
      for (size_t other = 0; other < p; ++other)
      {
        if (element.properties[other].name == property.name)
        {
          error = "its element " + element.name + " has two properties named " + property.name;
          return false;
        }
      }
      const bool scalar = property.countSize == 0;
      x = x || (scalar && property.name == "x");
      y = y || (scalar && property.name == "y");
      z = z || (scalar && property.name == "z");
    }
    vertexHasCoordinates = vertexHasCoordinates || (element.name == "vertex" && x && y && z);
  }
  if (!vertexHasCoordinates)
  {
    error = "it has no vertex element with x, y and z";
    return false;
  }
  return checkElementOrder(layout, error);
}

/// The header before `end_header`: the format line, and each element with its properties.
bool readLayout(const std::string& header, Layout& layout, std::string& error)
{
  std::istringstream lines(header);
  std::string line;
  while (std::getline(lines, line))
  {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (!checkHeaderLine(keyword, line, error))
    {
      return false;
    }
    if (keyword == "format")
    {
      if (!layout.format.empty())
      {
        error = "it has two format lines";
        return false;
      }
      words >> layout.format;
    }
    else if (keyword == "element")
    {
      Element element;
      std::string count;
      words >> element.name >> count;
      element.count = std::stoull(count);
      layout.elements.push_back(element);
    }
    else if (keyword == "property")
    {
      Property property;
      if (layout.elements.empty())
      {
        error = "the header has a property before any element";
        return false;
      }
      if (!readProperty(words, line, property, error))
      {
        return false;
      }
      layout.elements.back().properties.push_back(property);
    }
  }
  return checkElements(layout, error);
}

/// The words of a line as vtkPLYReader splits it: at spaces, tabs and carriage returns only.
std::vector<std::string> plyWords(const std::string& line)
{
  std::vector<std::string> words;
  for (std::size_t start = line.find_first_not_of(" \t\r"); start != std::string::npos;)
  {
    const std::size_t end = line.find_first_of(" \t\r", start);
    words.push_back(line.substr(start, end == std::string::npos ? end : end - start));
    start = end == std::string::npos ? end : line.find_first_not_of(" \t\r", end);
  }
  return words;
}

/// Whether a whole word is a number, as a value of an ASCII body must be.
bool parseNumber(const std::string& word, double& value)
{
  char* end = nullptr;
  value = std::strtod(word.c_str(), &end);
  return end == word.c_str() + word.size();
}

/// vtkPLYReader splits a text line only at spaces and tabs (and, in some versions, carriage
/// returns), and reads it in pieces of 4,096 bytes, so a form feed or a longer line makes it read
/// past a line's words (found by FuzzPLYCheck): the header and an ASCII body hold printable text
/// in short lines, with a carriage return only before a line feed.
bool checkText(const std::string& text, const char* part, std::string& error)
{
  constexpr std::size_t longestLine = 4000;
  std::size_t lineStart = 0;
  for (std::size_t i = 0; i < text.size(); ++i)
  {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n')
    {
      lineStart = i + 1;
      continue;
    }
    const bool lineEnd = c == '\r' && i + 1 < text.size() && text[i + 1] == '\n';
    if ((c < 0x20 && c != '\t' && !lineEnd) || c == 0x7f)
    {
      error = std::string("its ") + part + " holds the control character " +
        std::to_string(static_cast<int>(c)) + " at byte " + std::to_string(i);
      return false;
    }
    if (i - lineStart >= longestLine)
    {
      error = std::string("its ") + part + " has a line longer than " +
        std::to_string(longestLine) + " bytes";
      return false;
    }
  }
  return true;
}

/// vtkPLYReader's ASCII reading of the vertex and face elements writes outside its buffers at
/// a list property that it does not read itself (found by FuzzPLYCheck; binary files read
/// fine): those elements may hold no lists but the face's vertex indices and texture
/// coordinates.
bool asciiListsAreRead(const Layout& layout, std::string& error)
{
  for (const Element& element : layout.elements)
  {
    for (const Property& property : element.properties)
    {
      const bool read = isVertexIndexList(element, property) ||
        (element.name == "face" && property.name == "texcoord");
      if ((element.name == "vertex" || element.name == "face") && property.countSize > 0 && !read)
      {
        error = "its " + element.name + " element has the list property " + property.name +
          ", which VTK's PLY reader cannot skip in an ASCII file";
        return false;
      }
    }
  }
  return true;
}

/// Whether an ASCII body holds a number for every property and list entry announced.
bool checkAsciiBody(const std::string& body, const Layout& layout, std::string& error)
{
  if (!checkText(body, "ASCII body", error) || !asciiListsAreRead(layout, error))
  {
    return false;
  }
  const std::uint64_t vertices = vertexCount(layout);
  // vtkPLYReader reads an ASCII item from one line and reads past the line's words when they
  // are too few (found by FuzzPLYCheck): each item must have its values on its own line.
  std::istringstream lines(body);
  std::string line;
  for (const Element& element : layout.elements)
  {
    for (std::uint64_t i = 0; i < element.count; ++i)
    {
      if (!std::getline(lines, line))
      {
        line.clear();
      }
      else if (lines.eof())
      {
        // vtkPLYReader reads no words from a last line without its line feed, and asserts.
        error = "the last line of the body, element " + element.name + " " + std::to_string(i) +
          ", does not end with a line feed (the file is truncated)";
        return false;
      }
      const std::vector<std::string> words = plyWords(line);
      std::size_t next = 0;
      const auto readValue = [&](double& value)
      { return next < words.size() && parseNumber(words[next++], value); };
      for (const Property& property : element.properties)
      {
        double value;
        if (!readValue(value))
        {
          error = "the line of element " + element.name + " " + std::to_string(i) + " of " +
            std::to_string(element.count) + " ends before its values do (it is truncated or " +
            "malformed)";
          return false;
        }
        if (property.countSize == 0)
        {
          continue;
        }
        if (value < 0 || value > 1e6)
        {
          error = "a list in element " + element.name + " has a bad length";
          return false;
        }
        const bool indices = isVertexIndexList(element, property);
        for (long long k = 0; k < static_cast<long long>(value); ++k)
        {
          double entry;
          if (!readValue(entry))
          {
            error = "the line of element " + element.name + " " + std::to_string(i) +
              " ends inside a list (it is truncated or malformed)";
            return false;
          }
          if (indices && !(entry >= 0 && entry < static_cast<double>(vertices)))
          {
            error = badIndexError(element, i, vertices);
            return false;
          }
        }
      }
    }
  }
  return true;
}

/// The unsigned integer of `length` bytes at `at`, in the file's byte order (`little`).
std::uint64_t readUnsigned(const std::string& bytes, std::size_t at, int length, bool little)
{
  std::uint64_t value = 0;
  for (int b = 0; b < length; ++b)
  {
    const int shift = 8 * (little ? b : length - 1 - b);
    value |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + b])) << shift;
  }
  return value;
}

/// Whether the list entry at `at` names one of the `vertices` vertices.
bool namesAVertex(const std::string& bytes, std::size_t at, const Property& property, bool little,
  std::uint64_t vertices)
{
  const std::uint64_t raw = readUnsigned(bytes, at, property.size, little);
  if (property.floatEntry)
  {
    double value;
    if (property.size == 4)
    {
      const auto bits = static_cast<std::uint32_t>(raw);
      float single;
      std::memcpy(&single, &bits, sizeof single);
      value = single;
    }
    else
    {
      std::memcpy(&value, &raw, sizeof value);
    }
    return value >= 0 && value < static_cast<double>(vertices);
  }
  const bool negative = property.signedEntry && (raw >> (8 * property.size - 1)) != 0;
  return !negative && raw < vertices;
}

/// The bytes one binary item of `element` takes, from `at`; past `size` when they run out.
/// Lists read their counts in the file's byte order (`little`). A vertex index list whose
/// entries leave the `vertices` sets `badIndex`.
std::size_t binaryItemEnd(const std::string& bytes, std::size_t at, const Element& element,
  bool little, std::uint64_t vertices, bool& badIndex)
{
  const std::size_t size = bytes.size();
  for (const Property& property : element.properties)
  {
    std::uint64_t entries = 1;
    if (property.countSize > 0)
    {
      if (size - at < static_cast<std::size_t>(property.countSize))
      {
        return size + 1;
      }
      entries = readUnsigned(bytes, at, property.countSize, little);
      at += static_cast<std::size_t>(property.countSize);
    }
    const std::uint64_t length = entries * static_cast<std::uint64_t>(property.size);
    if (length > size - at)
    {
      return size + 1;
    }
    if (isVertexIndexList(element, property))
    {
      for (std::uint64_t k = 0; k < entries && !badIndex; ++k)
      {
        badIndex = !namesAVertex(bytes, at + k * property.size, property, little, vertices);
      }
    }
    at += static_cast<std::size_t>(length);
  }
  return at;
}

/// Whether a binary body, from `at`, holds every element announced.
bool checkBinaryBody(
  const std::string& bytes, std::size_t at, const Layout& layout, bool little, std::string& error)
{
  const std::size_t size = bytes.size();
  const std::uint64_t vertices = vertexCount(layout);
  for (const Element& element : layout.elements)
  {
    bool fixed = true;
    std::uint64_t itemSize = 0;
    for (const Property& property : element.properties)
    {
      fixed = fixed && property.countSize == 0;
      itemSize += static_cast<std::uint64_t>(property.size);
    }
    if (fixed)
    {
      // One multiplication, checked against what is left, instead of a walk.
      if (itemSize > 0 && element.count > (size - at) / itemSize)
      {
        error = "the file is too short for its " + std::to_string(element.count) + " " +
          element.name + " elements (it is truncated)";
        return false;
      }
      at += static_cast<std::size_t>(element.count * itemSize);
      continue;
    }
    for (std::uint64_t i = 0; i < element.count; ++i)
    {
      bool badIndex = false;
      at = binaryItemEnd(bytes, at, element, little, vertices, badIndex);
      if (at > size)
      {
        error = "the file ends inside element " + element.name + " " + std::to_string(i) + " of " +
          std::to_string(element.count) + " (it is truncated)";
        return false;
      }
      if (badIndex)
      {
        error = badIndexError(element, i, vertices);
        return false;
      }
    }
  }
  return true;
}

/// Where the header's `end_header` line starts: the first line whose first word it is, as
/// vtkPLYReader reads it ("end_headerx" is no end); npos when there is none.
std::size_t endHeaderLine(const std::string& bytes)
{
  for (std::size_t start = 0; start < bytes.size();)
  {
    const std::size_t first = bytes.find_first_not_of(" \t\r", start);
    if (first != std::string::npos && bytes.compare(first, 10, "end_header") == 0 &&
      (first + 10 == bytes.size() || std::isspace(static_cast<unsigned char>(bytes[first + 10]))))
    {
      return first;
    }
    const std::size_t next = bytes.find('\n', start);
    if (next == std::string::npos)
    {
      break;
    }
    start = next + 1;
  }
  return std::string::npos;
}

} // namespace

bool checkPLYFile(const std::string& path, std::string& error)
{
  std::ifstream file(path, std::ios::binary);
  if (!file)
  {
    error = "cannot open the file";
    return false;
  }
  // One read of the whole file: a character at a time added 3 s to reading a 620 MB scan.
  file.seekg(0, std::ios::end);
  const std::streamoff length = file.tellg();
  file.seekg(0, std::ios::beg);
  if (!file || length < 0)
  {
    error = "cannot find the file's size";
    return false;
  }
  std::string bytes(static_cast<std::size_t>(length), '\0');
  if (!file.read(bytes.data(), length))
  {
    error = "cannot read the file";
    return false;
  }
  const std::size_t headerEnd = endHeaderLine(bytes);
  if (bytes.compare(0, 3, "ply") != 0 || headerEnd == std::string::npos)
  {
    error = "it is not a PLY file (no 'ply' ... 'end_header' header)";
    return false;
  }
  std::size_t at = bytes.find('\n', headerEnd);
  at = at == std::string::npos ? bytes.size() : at + 1;
  Layout layout;
  if (!checkText(bytes.substr(0, at), "header", error) ||
    !readLayout(bytes.substr(0, headerEnd), layout, error) ||
    !facesHaveVertexIndices(layout, error))
  {
    return false;
  }
  if (layout.format == "ascii")
  {
    return checkAsciiBody(bytes.substr(at), layout, error);
  }
  const bool little = layout.format == "binary_little_endian";
  if (!little && layout.format != "binary_big_endian")
  {
    error = "the PLY format '" + layout.format +
      "' is none of ascii, binary_little_endian and binary_big_endian";
    return false;
  }
  return checkBinaryBody(bytes, at, layout, little, error);
}

} // namespace bridge
} // namespace swm
