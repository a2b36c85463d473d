// A model played through files: each request is written to a folder, and the answer is read
// back from a file someone (a person, a script, another program) writes there. With it the
// language-model roles run where no model endpoint exists, and their prompts can be read and
// answered by hand.
//
// Request N (numbered from 1 past the highest already in the folder):
//   req-N.json   everything the request carries: system prompt, messages (text parts, and image
//                parts as file names), the JSON schema asked for, sampling settings, and the
//                answer file's name
//   req-N.md     the same to read: the prompt text with each image's file name in place
//   req-N-img-K.png  the request's images
// The answer: ans-N.txt, the model's text (for a schema: the JSON, bare or in prose). Write it
// to another name and rename it, or write it at once: a file is taken when its size has not
// changed for half a second.
#pragma once

#include <atomic>
#include <filesystem>
#include <iosfwd>
#include <mutex>
#include <string>

#include "replan/llm/chat_model.h"

namespace replan {

class FileRelayChatModel : public ChatModel {
 public:
  // `timeout_s`: how long to wait for an answer (and at most the request's own deadline).
  // `stop` (may be null): set, the wait ends with a ChatError of kind kInterrupted.
  FileRelayChatModel(std::filesystem::path dir, double timeout_s, const std::atomic<bool>* stop = nullptr);

  ChatResponse Complete(const ChatRequest& request) override;
  std::string Name() const override { return "files:" + dir_.string(); }

  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  double timeout_s_;
  const std::atomic<bool>* stop_;
  std::atomic<int> next_;
};

// A model played in the terminal: each request is printed to stderr (its images saved as files
// in `image_dir`, named in the text) and the answer is read from stdin up to a line holding only
// "." or the end of input. Requests are taken one at a time.
class TerminalChatModel : public ChatModel {
 public:
  TerminalChatModel(std::filesystem::path image_dir, std::istream& in, std::ostream& out);

  ChatResponse Complete(const ChatRequest& request) override;
  std::string Name() const override { return "human"; }

 private:
  std::filesystem::path image_dir_;
  std::istream& in_;
  std::ostream& out_;
  std::mutex mutex_;
  int next_ = 1;
};

// The request as a person reads it (Markdown): system prompt, messages with each image's file
// name (or, with `full_image_paths`, its path) in its place, the answer format. Writes the
// images into `dir` as <stem>-img-K.<ext>; `messages` (may be null) gets the messages as JSON
// with image parts naming those files.
std::string WriteReadableRequest(const ChatRequest& request, const std::filesystem::path& dir,
                                 const std::string& stem, nlohmann::json* messages,
                                 bool full_image_paths = false);

}  // namespace replan
