// The words for the solver's enumerated settings, one table per setting: the command line reads
// them, the run summary writes them back.
#pragma once

#include <string>
#include <vector>

#include "solver.h"

namespace radiosity {

template <class Setting>
struct SettingWord {
  const char* word;
  Setting value;
};

inline constexpr SettingWord<UnshotMode> kUnshotWords[] = {{"immediate", UnshotMode::Immediate},
                                                           {"deferred", UnshotMode::Deferred}};
inline constexpr SettingWord<ShareBy> kShareByWords[] = {{"actual", ShareBy::ActualCrossings},
                                                         {"expected", ShareBy::ExpectedCrossings}};
inline constexpr SettingWord<HierarchyRequest::Sharing> kLineSharingWords[] = {
    {"density", HierarchyRequest::Sharing::Density},
    {"patches", HierarchyRequest::Sharing::Patches},
    {"need", HierarchyRequest::Sharing::Need}};

inline const auto& wordsOf(UnshotMode) { return kUnshotWords; }
inline const auto& wordsOf(ShareBy) { return kShareByWords; }
inline const auto& wordsOf(HierarchyRequest::Sharing) { return kLineSharingWords; }

template <class Setting>
const char* wordFor(Setting value) {
  for (const auto& entry : wordsOf(value))
    if (entry.value == value) return entry.word;
  return "";  // unreachable: every value has its word
}

// `word` is one of the setting's words (the command line checks it first).
template <class Setting>
Setting settingFromWord(const std::string& word) {
  for (const auto& entry : wordsOf(Setting{}))
    if (word == entry.word) return entry.value;
  return Setting{};
}

// All of a setting's words, in the table's order, for the command line's check and help.
template <class Setting>
std::vector<std::string> allWords() {
  std::vector<std::string> words;
  for (const auto& entry : wordsOf(Setting{})) words.emplace_back(entry.word);
  return words;
}

}  // namespace radiosity
