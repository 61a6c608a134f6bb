// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
#include "vtkOFFReader.h"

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

#include <charconv>
#include <cmath>
#include <sstream>
#include <string_view>
#include <vector>

vtkStandardNewMacro(vtkOFFReader);

namespace
{
using centerlinevote::Lines;
using centerlinevote::Tokens;

struct Header
{
  bool Normals = false;
  bool Valid = false;
  std::string Unsupported;
};

// The keyword is [ST][C][N][4][n]OFF; this reader takes the 3D ones.
Header ParseKeyword(std::string_view word)
{
  Header h;
  if (word.size() < 3 || word.substr(word.size() - 3) != "OFF")
  {
    return h;
  }
  std::string_view prefix = word.substr(0, word.size() - 3);
  if (prefix.substr(0, 2) == "ST")
  {
    prefix.remove_prefix(2);
  }
  if (!prefix.empty() && prefix.front() == 'C')
  {
    prefix.remove_prefix(1);
  }
  if (!prefix.empty() && prefix.front() == 'N')
  {
    h.Normals = true;
    prefix.remove_prefix(1);
  }
  if (!prefix.empty() && (prefix.front() == '4' || prefix.front() == 'n'))
  {
    h.Unsupported = "only 3D OFF files are supported, not " + std::string(word);
    prefix.remove_prefix(1);
  }
  h.Valid = prefix.empty();
  return h;
}
} // namespace

//------------------------------------------------------------------------------
vtkOFFReader::vtkOFFReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
int vtkOFFReader::CanReadFile(const char* fileName)
{
  const std::string head = centerlinevote::ReadHead(fileName, 1024);
  Lines lines(head.data(), head.data() + head.size());
  std::string_view line;
  if (!lines.Next(line))
  {
    return 0;
  }
  return ParseKeyword(Tokens(line).Word()).Valid ? 1 : 0;
}

//------------------------------------------------------------------------------
int vtkOFFReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  std::string storage, name, error;
  const std::string* text = centerlinevote::ReaderText(
    this->ReadFromInputString, this->InputString, this->FileName, "OFF file", storage, name, error);
  if (!text)
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  return this->Parse(*text, name, output);
}

//------------------------------------------------------------------------------
void vtkOFFReader::SetInputString(const std::string& text)
{
  if (text != this->InputString)
  {
    this->InputString = text;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkOFFReader::Parse(const std::string& buffer, const std::string& name, vtkPolyData* output)
{
  auto fail = [&](long line, const std::string& what)
  {
    vtkErrorMacro(<< name << (line > 0 ? ", line " + std::to_string(line) : "") << ": " << what
                  << ".");
    output->Initialize();
    return 0;
  };

  Lines lines(buffer.data(), buffer.data() + buffer.size());
  std::string_view line;
  if (!lines.Next(line))
  {
    return fail(0, "the file is empty, not an OFF file");
  }
  Tokens headerTokens(line);
  const std::string_view keyword = headerTokens.Word();
  const Header header = ParseKeyword(keyword);
  if (!header.Valid)
  {
    return fail(lines.GetLineNumber(),
      "not an OFF file: it must start with OFF, COFF, NOFF or CNOFF, not '" +
        std::string(keyword.substr(0, 40)) + "'");
  }
  if (!header.Unsupported.empty())
  {
    return fail(lines.GetLineNumber(), header.Unsupported);
  }
  long long counts[3] = { 0, 0, 0 };
  int found = 0;
  Tokens* countTokens = &headerTokens;
  Tokens nextTokens("");
  if (headerTokens.AtEnd())
  {
    if (!lines.Next(line))
    {
      return fail(lines.GetLineNumber(), "the file ends before the vertex and face counts");
    }
    nextTokens = Tokens(line);
    countTokens = &nextTokens;
  }
  else
  {
    Tokens probe = headerTokens;
    if (probe.Word() == "BINARY")
    {
      return fail(lines.GetLineNumber(), "binary OFF is not supported; convert it to ASCII");
    }
  }
  while (found < 3 && countTokens->Read(counts[found]))
  {
    ++found;
  }
  if (found < 2 || !countTokens->AtEnd() || counts[0] < 0 || counts[1] < 0)
  {
    return fail(
      lines.GetLineNumber(), "expected the counts 'vertices faces edges' (non-negative integers)");
  }
  const long long nv = counts[0];
  const long long nf = counts[1];
  // Every vertex line takes at least 6 bytes and every face line 8: counts above
  // that cannot be right, and must not be allocated.
  if (nv > static_cast<long long>(buffer.size() / 6) ||
    nf > static_cast<long long>(buffer.size() / 8))
  {
    return fail(lines.GetLineNumber(),
      "the counts (" + std::to_string(nv) + " vertices, " + std::to_string(nf) +
        " faces) are larger than the file can hold: the file is truncated or the counts are wrong");
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nv);
  vtkNew<vtkFloatArray> normals;
  if (header.Normals)
  {
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(nv);
  }
  const double total = static_cast<double>(nv + nf) + 1;
  for (long long i = 0; i < nv; ++i)
  {
    if (!lines.Next(line))
    {
      return fail(0,
        "the file ends after " + std::to_string(i) + " of its " + std::to_string(nv) +
          " vertices (truncated)");
    }
    Tokens t(line);
    double v[6];
    const int wanted = header.Normals ? 6 : 3;
    for (int k = 0; k < wanted; ++k)
    {
      if (!t.Read(v[k]))
      {
        return fail(lines.GetLineNumber(),
          "vertex " + std::to_string(i) + " needs " + std::to_string(wanted) + " numbers");
      }
      if (!std::isfinite(v[k]))
      {
        return fail(lines.GetLineNumber(),
          "vertex " + std::to_string(i) + " has a non-finite value (NaN or infinity)");
      }
    }
    points->SetPoint(i, v);
    if (header.Normals)
    {
      normals->SetTuple(i, v + 3);
    }
    if ((i & 0xfffff) == 0)
    {
      this->UpdateProgress(i / total);
    }
  }

  vtkNew<vtkIdTypeArray> offsets;
  vtkNew<vtkIdTypeArray> connectivity;
  offsets->SetNumberOfTuples(nf + 1);
  offsets->SetValue(0, 0);
  connectivity->Allocate(3 * nf);
  for (long long f = 0; f < nf; ++f)
  {
    if (!lines.Next(line))
    {
      return fail(0,
        "the file ends after " + std::to_string(f) + " of its " + std::to_string(nf) +
          " faces (truncated)");
    }
    Tokens t(line);
    long long n = 0;
    if (!t.Read(n))
    {
      return fail(lines.GetLineNumber(),
        "face " + std::to_string(f) + " must start with its number of vertices");
    }
    if (n < 3)
    {
      return fail(lines.GetLineNumber(),
        "face " + std::to_string(f) + " has " + std::to_string(n) +
          " vertices; a face needs at least 3");
    }
    for (long long k = 0; k < n; ++k)
    {
      long long id = -1;
      if (!t.Read(id))
      {
        return fail(lines.GetLineNumber(),
          "face " + std::to_string(f) + " lists fewer than its " + std::to_string(n) +
            " vertex indices");
      }
      if (id < 0 || id >= nv)
      {
        return fail(lines.GetLineNumber(),
          "face " + std::to_string(f) + " uses vertex " + std::to_string(id) + ", outside [0, " +
            std::to_string(nv) + ")");
      }
      connectivity->InsertNextValue(static_cast<vtkIdType>(id));
    }
    offsets->SetValue(f + 1, connectivity->GetNumberOfTuples());
    if ((f & 0xfffff) == 0)
    {
      this->UpdateProgress((nv + f) / total);
    }
  }

  output->SetPoints(points);
  if (nf > 0)
  {
    vtkNew<vtkCellArray> polys;
    polys->SetData(offsets, connectivity);
    output->SetPolys(polys);
  }
  else if (nv > 0)
  {
    // A point cloud: one vertex cell per point so that it shows and filters well.
    vtkNew<vtkIdTypeArray> vertexOffsets;
    vtkNew<vtkIdTypeArray> vertexIds;
    vertexOffsets->SetNumberOfTuples(nv + 1);
    vertexIds->SetNumberOfTuples(nv);
    for (vtkIdType i = 0; i <= nv; ++i)
    {
      vertexOffsets->SetValue(i, i);
      if (i < nv)
      {
        vertexIds->SetValue(i, i);
      }
    }
    vtkNew<vtkCellArray> verts;
    verts->SetData(vertexOffsets, vertexIds);
    output->SetVerts(verts);
  }
  if (header.Normals)
  {
    output->GetPointData()->SetNormals(normals);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "ReadFromInputString: " << this->ReadFromInputString << "\n";
}
