// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) CenterlineVote developers
/**
 * Internal to CenterlineVote::Filters (not installed, not wrapped).
 *
 * For filters that run other filters inside: collect the inner filters' error and
 * warning messages (so that the outer one reports them once, as its own) and keep their
 * executives' "returned failure" lines out of the output window.
 */
#ifndef CenterlineVoteInnerErrors_h
#define CenterlineVoteInnerErrors_h

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkNew.h"

#include "vtkSmartPointer.h"
#include <cctype>

#include <string>
#include <utility>
#include <vector>

namespace centerlinevote
{
// Collects the errors of an inner filter so that the composite reports them as its own.
struct InnerErrors
{
  std::string Messages; // errors
  std::string Warnings;
  vtkNew<vtkCallbackCommand> Command;
  InnerErrors()
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback(
      [](vtkObject*, unsigned long event, void* self, void* message)
      {
        // The message reads "ERROR: In file, line N\nvtkClass (address): text": keep the text.
        auto* errors = static_cast<InnerErrors*>(self);
        std::string& messages =
          event == vtkCommand::ErrorEvent ? errors->Messages : errors->Warnings;
        std::string text = message ? static_cast<const char*>(message) : "unknown error";
        const size_t start = text.find("): ");
        if (start != std::string::npos)
        {
          text = text.substr(start + 3);
        }
        while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
        {
          text.pop_back();
        }
        messages += (messages.empty() ? "" : " ") + text;
      });
  }
  /** Collect `algorithm`'s messages while this lives (the observers go with it). */
  void Watch(vtkAlgorithm* algorithm)
  {
    this->Observed.push_back(
      { algorithm, algorithm->AddObserver(vtkCommand::ErrorEvent, this->Command) });
    this->Observed.push_back(
      { algorithm, algorithm->AddObserver(vtkCommand::WarningEvent, this->Command) });
    // The executive then says the algorithm "returned failure": nothing to add.
    this->Observed.push_back({ algorithm->GetExecutive(),
      algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Silence) });
  }
  ~InnerErrors()
  {
    for (const auto& [object, tag] : this->Observed)
    {
      object->RemoveObserver(tag);
    }
  }
  InnerErrors(const InnerErrors&) = delete;
  InnerErrors& operator=(const InnerErrors&) = delete;
  std::vector<std::pair<vtkSmartPointer<vtkObject>, unsigned long>> Observed;
  vtkNew<vtkCallbackCommand> Silence;
};
} // namespace centerlinevote

#endif
