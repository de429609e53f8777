#include "vtkRobustXMLPolyDataReader.h"

#include "vtkObjectFactory.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"

#include <cctype>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#include <expat.h>

namespace
{

/// vtkXMLDataParser with Expat's reparse deferral turned off on every parser it creates.
class vtkNoDeferralXMLDataParser : public vtkXMLDataParser
{
public:
  static vtkNoDeferralXMLDataParser* New();
  vtkTypeMacro(vtkNoDeferralXMLDataParser, vtkXMLDataParser);

protected:
  int CreateParser() override
  {
    if (!this->Superclass::CreateParser())
    {
      return 0;
    }
#if defined(SWM_HAVE_XML_SETREPARSEDEFERRALENABLED)
    XML_SetReparseDeferralEnabled(static_cast<XML_Parser>(this->Parser), XML_FALSE);
#endif
    return 1;
  }
};

vtkStandardNewMacro(vtkNoDeferralXMLDataParser);

} // namespace

vtkStandardNewMacro(vtkRobustXMLPolyDataReader);

//------------------------------------------------------------------------------
void vtkRobustXMLPolyDataReader::CreateXMLParser()
{
  if (this->XMLParser)
  {
    this->DestroyXMLParser();
  }
  this->XMLParser = vtkNoDeferralXMLDataParser::New();
}

//------------------------------------------------------------------------------
const std::string& vtkRobustXMLPolyDataReader::Source()
{
  if (!this->SourceLoaded)
  {
    this->SourceLoaded = true;
    if (this->ReadFromInputString)
    {
      this->SourceBytes = this->InputString;
    }
    else if (this->FileName)
    {
      std::ifstream file(this->FileName, std::ios::binary);
      this->SourceBytes.assign(
        (std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    }
  }
  return this->SourceBytes;
}

namespace
{

/// The value of a base64 digit; -1 for anything else.
int base64Digit(char c)
{
  if (c >= 'A' && c <= 'Z')
    return c - 'A';
  if (c >= 'a' && c <= 'z')
    return c - 'a' + 26;
  if (c >= '0' && c <= '9')
    return c - '0' + 52;
  return c == '+' ? 62 : (c == '/' ? 63 : -1);
}

/// Decodes `bytes` bytes of base64 starting at `text[at]`; false when the text runs out.
bool decodeBase64(const std::string& text, size_t at, size_t bytes, std::string& out)
{
  out.clear();
  unsigned buffer = 0;
  int bits = 0;
  for (size_t i = at; i < text.size() && out.size() < bytes; ++i)
  {
    const int digit = base64Digit(text[i]);
    if (digit < 0)
    {
      if (text[i] == '=' || !std::isspace(static_cast<unsigned char>(text[i])))
      {
        break;
      }
      continue;
    }
    buffer = (buffer << 6) | static_cast<unsigned>(digit);
    bits += 6;
    if (bits >= 8)
    {
      bits -= 8;
      out.push_back(static_cast<char>((buffer >> bits) & 0xFF));
    }
  }
  return out.size() == bytes;
}

void collectDataArrays(vtkXMLDataElement* element, std::vector<vtkXMLDataElement*>& arrays)
{
  for (int i = 0; i < element->GetNumberOfNestedElements(); ++i)
  {
    vtkXMLDataElement* nested = element->GetNestedElement(i);
    if (std::strcmp(nested->GetName(), "DataArray") == 0)
    {
      arrays.push_back(nested);
    }
    collectDataArrays(nested, arrays);
  }
}

} // namespace

//------------------------------------------------------------------------------
int vtkRobustXMLPolyDataReader::ReadPiece(vtkXMLDataElement* ePiece)
{
  if (!this->Superclass::ReadPiece(ePiece))
  {
    return 0;
  }
  if (this->Piece == 0)
  {
    this->SourceLoaded = false; // a new read, perhaps of another file
  }
  const int checked = this->CheckPiece(ePiece);
  if (this->Piece == this->NumberOfPieces - 1)
  {
    this->SourceBytes = std::string();
    this->SourceLoaded = false;
  }
  return checked;
}

//------------------------------------------------------------------------------
int vtkRobustXMLPolyDataReader::CheckPiece(vtkXMLDataElement* ePiece)
{
  vtkXMLDataElement* root = this->XMLParser->GetRootElement();
  const bool compressed = root && root->GetAttribute("compressor");
  const double size = static_cast<double>(this->Source().size());
  const double most = compressed ? 1032.0 * size : size;
  const double counts[] = { static_cast<double>(this->NumberOfPoints[this->Piece]),
    static_cast<double>(this->NumberOfVerts[this->Piece]),
    static_cast<double>(this->NumberOfLines[this->Piece]),
    static_cast<double>(this->NumberOfStrips[this->Piece]),
    static_cast<double>(this->NumberOfPolys[this->Piece]) };
  for (const double count : counts)
  {
    if (count < 0.0 || count > most)
    {
      vtkErrorMacro("The file is corrupt: piece " << this->Piece << " claims " << count
                                                  << " points or cells in " << size << " bytes.");
      return 0;
    }
  }
  if (!compressed)
  {
    return 1;
  }
  // Each compressed array starts with its block count; the block sizes that follow must fit.
  const char* headerType = root->GetAttribute("header_type");
  const size_t word = headerType && std::strcmp(headerType, "UInt64") == 0 ? 8 : 4;
  const char* byteOrder = root->GetAttribute("byte_order");
  const bool bigEndian = byteOrder && std::strcmp(byteOrder, "BigEndian") == 0;
  vtkXMLDataElement* appended = root->FindNestedElementWithName("AppendedData");
  const char* encoding = appended ? appended->GetAttribute("encoding") : nullptr;
  const bool rawAppended = encoding && std::strcmp(encoding, "raw") == 0;
  const std::string& source = this->Source();
  std::vector<vtkXMLDataElement*> arrays;
  collectDataArrays(ePiece, arrays);
  for (vtkXMLDataElement* array : arrays)
  {
    const char* format = array->GetAttribute("format");
    vtkTypeInt64 offset = 0;
    if (!format || std::strcmp(format, "appended") != 0 || !appended ||
      !array->GetScalarAttribute("offset", offset))
    {
      continue; // inline arrays: their text bounds them, and VTK checks it
    }
    const vtkTypeInt64 start = this->XMLParser->GetAppendedDataPosition() + offset;
    if (offset < 0 || start < 0 || static_cast<double>(start) >= size)
    {
      vtkErrorMacro("The file is corrupt: array "
        << (array->GetAttribute("Name") ? array->GetAttribute("Name") : "")
        << " starts beyond its end.");
      return 0;
    }
    std::string header;
    if (rawAppended)
    {
      header = source.substr(static_cast<size_t>(start), word);
    }
    else if (!decodeBase64(source, static_cast<size_t>(start), 3 * word, header))
    {
      header.clear();
    }
    if (header.size() < word)
    {
      vtkErrorMacro("The file is truncated inside its appended data.");
      return 0;
    }
    double blocks = 0.0;
    for (size_t b = 0; b < word; ++b)
    {
      const auto byte = static_cast<unsigned char>(header[bigEndian ? b : word - 1 - b]);
      blocks = blocks * 256.0 + byte;
    }
    const double left = size - static_cast<double>(start);
    if (blocks * static_cast<double>(word) > left)
    {
      vtkErrorMacro("The file is corrupt: a compressed array claims " << blocks << " blocks in the "
                                                                      << left << " bytes left.");
      return 0;
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkRobustXMLPolyDataReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
