// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * @class   vtkOFFReader
 * @brief   read a mesh or point cloud in the Object File Format (.off)
 *
 * Reads the ASCII OFF format of Geomview, used by many scanners and by the data of
 * the original confidence-vote method: a header `OFF` (or `COFF`, `NOFF`, `CNOFF`,
 * whose vertex lines carry a colour, a normal, or both), a line with the numbers of
 * vertices, faces and edges, then one vertex per line (`x y z`, then `nx ny nz` for
 * NOFF, then colour values, which are ignored), then one face per line (`n i0 ... i(n-1)`,
 * then optional colour values, ignored). `#` starts a comment.
 *
 * Output: a vtkPolyData with the vertices as points (double precision) and the faces
 * as polygons. A file with no faces is a point cloud: every point is a vertex cell.
 * The normals of a NOFF file become the point-data array `Normals`.
 *
 * A malformed file (no header, binary OFF, counts that do not match, a short
 * vertex or face line, a face index out of range, a face of fewer than 3 vertices,
 * a non-finite coordinate) gives an error naming the line and an empty output.
 *
 * @sa vtkNormalAccumulation vtkCenterlineExtraction
 */
#ifndef vtkOFFReader_h
#define vtkOFFReader_h

#include "CenterlineVoteFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class CENTERLINEVOTEFILTERS_EXPORT vtkOFFReader : public vtkPolyDataAlgorithm
{
public:
  static vtkOFFReader* New();
  vtkTypeMacro(vtkOFFReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The file to read. */
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Read the OFF text in InputString instead of FileName (off by default), like
   * vtkPLYReader and vtkSTLReader do.
   */
  vtkSetMacro(ReadFromInputString, bool);
  vtkGetMacro(ReadFromInputString, bool);
  vtkBooleanMacro(ReadFromInputString, bool);
  void SetInputString(const std::string& text);
  const std::string& GetInputString() const { return this->InputString; }
  ///@}

  /** 1 when the file starts like an OFF file (for ParaView's reader factory). */
  static int CanReadFile(const char* fileName);

protected:
  vtkOFFReader();
  ~vtkOFFReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  bool ReadFromInputString = false;
  std::string InputString;

private:
  /** Parse `text` (from `name`) into `output`; 0 and an error on malformed text. */
  int Parse(const std::string& text, const std::string& name, vtkPolyData* output);

  vtkOFFReader(const vtkOFFReader&) = delete;
  void operator=(const vtkOFFReader&) = delete;
};

#endif
