// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "vtkPointListReader.h"

#include "Private/IO/TextLines.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>
#include <vector>

vtkStandardNewMacro(vtkPointListReader);

namespace
{
using centerlinevote::Lines;
using centerlinevote::Tokens;

// The delimiter of a line: a comma, else a semicolon, else blanks (0).
char DelimiterOf(std::string_view line)
{
  if (line.find(',') != std::string_view::npos)
  {
    return ',';
  }
  return line.find(';') != std::string_view::npos ? ';' : 0;
}

// How many numbers the line holds when it holds nothing else; -1 otherwise.
int CountNumbers(std::string_view line, char delimiter)
{
  Tokens tokens(line, delimiter);
  double value;
  int count = 0;
  while (tokens.Read(value))
  {
    ++count;
  }
  return tokens.AtEnd() ? count : -1;
}

// A column's name, lower case, without quotes, blanks or CloudCompare's leading "//".
std::string ColumnName(std::string_view word)
{
  std::string name;
  for (char c : word)
  {
    if (c != '"' && c != '\'' && c != '/' && !std::isspace(static_cast<unsigned char>(c)))
    {
      name += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
  }
  return name;
}

// Which column holds axis `a` (0, 1, 2) of the coordinates (`normal` false) or of the
// normal; -1 when none is named so.
int FindColumn(const std::vector<std::string>& names, int a, bool normal)
{
  const char axis = "xyz"[a];
  for (size_t c = 0; c < names.size(); ++c)
  {
    const std::string& n = names[c];
    const bool match = normal
      ? (n == std::string("n") + axis || n == std::string("n_") + axis ||
          n == std::string("normal_") + axis || n == std::string("normal") + axis ||
          n == std::string("normals_") + axis)
      : n == std::string(1, axis);
    if (match)
    {
      return static_cast<int>(c);
    }
  }
  return -1;
}

std::string Quoted(std::string_view word)
{
  return "'" + std::string(word.substr(0, 40)) + "'";
}
} // namespace

//------------------------------------------------------------------------------
vtkPointListReader::vtkPointListReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
int vtkPointListReader::CanReadFile(const char* fileName)
{
  const std::string head = centerlinevote::ReadHead(fileName, 4096);
  Lines lines(head.data(), head.data() + head.size());
  std::string_view line;
  for (int k = 0; k < 8 && lines.Next(line); ++k)
  {
    if (CountNumbers(line, DelimiterOf(line)) >= 3)
    {
      return 1;
    }
  }
  return 0;
}

//------------------------------------------------------------------------------
int vtkPointListReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  std::string storage, name, error;
  const std::string* text = centerlinevote::ReaderText(this->ReadFromInputString, this->InputString,
    this->FileName, "point list", storage, name, error);
  if (!text)
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  return this->Parse(*text, name, output);
}

//------------------------------------------------------------------------------
void vtkPointListReader::SetInputString(const std::string& text)
{
  if (text != this->InputString)
  {
    this->InputString = text;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkPointListReader::Parse(
  const std::string& buffer, const std::string& name, vtkPolyData* output)
{
  auto fail = [&](long line, const std::string& what)
  {
    vtkErrorMacro(<< name << (line > 0 ? ", line " + std::to_string(line) : "") << ": " << what
                  << ".");
    output->Initialize();
    return 0;
  };

  // The header (lines before the first line of numbers), then the first point.
  Lines lines(buffer.data(), buffer.data() + buffer.size());
  std::string_view line, header;
  int columns = -1;
  char delimiter = 0;
  while (lines.Next(line))
  {
    const char d = DelimiterOf(line);
    const int count = CountNumbers(line, d);
    if (count == 1) // a .pts file's point count
    {
      continue;
    }
    if (count < 0)
    {
      header = line;
      continue;
    }
    columns = count;
    delimiter = d;
    break;
  }
  if (columns < 0)
  {
    return fail(0, "no point in it: no line of numbers x y z");
  }
  const long first = lines.GetLineNumber();
  if (columns < 3)
  {
    return fail(first,
      "a point needs three coordinates x y z, and this line has " + std::to_string(columns) +
        " value" + (columns == 1 ? "" : "s"));
  }

  // Which columns are what: named by the header, else x y z [nx ny nz].
  std::array<int, 3> xyz = { 0, 1, 2 }, normal = { -1, -1, -1 };
  std::vector<std::string> names;
  if (!header.empty())
  {
    Tokens words(header, DelimiterOf(header));
    for (std::string_view w = words.Word(); !w.empty(); w = words.Word())
    {
      names.push_back(ColumnName(w));
    }
  }
  if (static_cast<int>(names.size()) == columns)
  {
    for (int a = 0; a < 3; ++a)
    {
      xyz[a] = FindColumn(names, a, false) >= 0 ? FindColumn(names, a, false) : a;
      normal[a] = FindColumn(names, a, true);
    }
    if (*std::min_element(normal.begin(), normal.end()) < 0)
    {
      normal = { -1, -1, -1 }; // a normal needs its three columns
    }
  }
  else if (columns == 6)
  {
    normal = { 3, 4, 5 };
  }
  const bool hasNormals = normal[0] >= 0;

  std::vector<double> coordinates;
  std::vector<float> normals;
  const size_t expected = static_cast<size_t>(std::count(buffer.begin(), buffer.end(), '\n')) + 1;
  coordinates.reserve(3 * expected);
  if (hasNormals)
  {
    normals.reserve(3 * expected);
  }
  std::vector<double> row(columns);
  do
  {
    Tokens tokens(line, delimiter);
    int found = 0;
    while (found < columns && tokens.Read(row[found]))
    {
      ++found;
    }
    const long number = lines.GetLineNumber();
    if (found < columns)
    {
      if (!tokens.AtEnd())
      {
        return fail(number, Quoted(tokens.Word()) + " is not a number");
      }
      return fail(number,
        "expected " + std::to_string(columns) + " values, as on line " + std::to_string(first) +
          ", and found " + std::to_string(found));
    }
    if (!tokens.AtEnd())
    {
      return fail(number,
        "expected " + std::to_string(columns) + " values, as on line " + std::to_string(first) +
          ", and found more");
    }
    for (int a = 0; a < 3; ++a)
    {
      for (int c : { xyz[a], normal[a] })
      {
        if (c >= 0 && !std::isfinite(row[c]))
        {
          return fail(number, "value " + std::to_string(c + 1) + " is not finite");
        }
      }
      coordinates.push_back(row[xyz[a]]);
      if (hasNormals)
      {
        normals.push_back(static_cast<float>(row[normal[a]]));
      }
    }
  } while (lines.Next(line));

  const vtkIdType n = static_cast<vtkIdType>(coordinates.size() / 3);
  vtkNew<vtkDoubleArray> data;
  data->SetNumberOfComponents(3);
  data->SetNumberOfTuples(n);
  std::copy(coordinates.begin(), coordinates.end(), data->GetPointer(0));
  vtkNew<vtkPoints> points;
  points->SetData(data);
  output->SetPoints(points);
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    offsets->SetValue(i, i);
    connectivity->SetValue(i, i);
  }
  offsets->SetValue(n, n);
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, connectivity);
  output->SetVerts(verts);
  if (hasNormals)
  {
    vtkNew<vtkFloatArray> array;
    array->SetName("Normals");
    array->SetNumberOfComponents(3);
    array->SetNumberOfTuples(n);
    std::copy(normals.begin(), normals.end(), array->GetPointer(0));
    output->GetPointData()->SetNormals(array);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkPointListReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "ReadFromInputString: " << this->ReadFromInputString << "\n";
}
