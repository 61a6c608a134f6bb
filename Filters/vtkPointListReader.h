// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * @class   vtkPointListReader
 * @brief   read a point cloud from a text list of points (.xyz, .txt, .csv, .pts)
 *
 * Reads the point lists that scanners, photogrammetry and LiDAR tools export: one
 * point per line, `x y z`, optionally followed by its normal `nx ny nz` and by other
 * values (intensity, colour), which are ignored. What the file holds is detected:
 *
 * - the delimiter, from the first point's line: a comma, else a semicolon, else blanks
 *   (spaces or tabs);
 * - header lines before the first point (any line that is not all numbers): the last
 *   one names the columns when it has as many fields as the points do. Names `x`,
 *   `y`, `z` place the coordinates, and `nx`, `ny`, `nz` (or `normal_x`,
 *   `normal_y`, `normal_z`, or `normalx`...) the normals, in any case; a line of a
 *   single number (the point count of a .pts file) is skipped;
 * - without names: the coordinates are the first three columns, and the next three
 *   are the normal when a line has exactly six values.
 *
 * `#` starts a comment. Every point's line must have the same number of values, all
 * finite: otherwise an error names the line (and what was found there) and the output
 * is empty.
 *
 * Output: a vtkPolyData of the points (double precision), one vertex cell each (so
 * that ParaView shows them), and the point-data array `Normals` when the file has
 * them. Without normals, vtkNormalAccumulation estimates them from the points.
 *
 * VTK's vtkDelimitedTextReader reads such tables but detects neither the delimiter
 * nor the header and names no line on an error; this reader reads the files the
 * command line tool is given.
 *
 * @sa vtkOFFReader vtkNormalAccumulation
 */
#ifndef vtkPointListReader_h
#define vtkPointListReader_h

#include "CenterlineVoteFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class CENTERLINEVOTEFILTERS_EXPORT vtkPointListReader : public vtkPolyDataAlgorithm
{
public:
  static vtkPointListReader* New();
  vtkTypeMacro(vtkPointListReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The file to read. */
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /** Read the text in InputString instead of FileName (off by default). */
  vtkSetMacro(ReadFromInputString, bool);
  vtkGetMacro(ReadFromInputString, bool);
  vtkBooleanMacro(ReadFromInputString, bool);
  void SetInputString(const std::string& text);
  const std::string& GetInputString() const { return this->InputString; }
  ///@}

  /** 1 when the file's first point line holds at least 3 numbers. */
  static int CanReadFile(const char* fileName);

protected:
  vtkPointListReader();
  ~vtkPointListReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  bool ReadFromInputString = false;
  std::string InputString;

private:
  int Parse(const std::string& text, const std::string& name, vtkPolyData* output);

  vtkPointListReader(const vtkPointListReader&) = delete;
  void operator=(const vtkPointListReader&) = delete;
};

#endif
