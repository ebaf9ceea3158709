#include "app/ui/transfer_dialog.h"

#include <exception>

#include "core/base/error.h"

namespace sk::ui {

TransferDialog::TransferDialog(SourceLoader load_source, TargetLoader load_target,
                               TransferRunner runner)
    : load_source_(std::move(load_source)),
      load_target_(std::move(load_target)),
      runner_(std::move(runner)) {}

TransferDialog::~TransferDialog() = default;  // run_ cancels and joins

void TransferDialog::set_target_document(std::shared_ptr<const Document> target) {
  target_ = std::move(target);
  target_is_open_document_ = target_ != nullptr;
  if (target_) target_path = target_->path;
}

bool TransferDialog::load() {
  if (state_ != State::choosing) return false;
  message_.clear();
  try {
    if (source_path.empty()) throw Error("source", "choose a source file");
    auto source = std::make_shared<Document>(load_source_(source_path, source_sculpt_objs));
    if (source->sculpts.empty()) throw Error(source_path, "has no sculpts (morph targets) to transfer");
    if (!target_is_open_document_) {
      if (target_path.empty()) throw Error("target", "choose a target file");
      target_ = std::make_shared<Document>(load_target_(target_path));
    }
    check_same_connectivity(*source->topology, source_path, *target_->topology, target_path);
    source_ = std::move(source);
  } catch (const std::exception& e) {
    message_ = e.what();
    return false;
  }
  chosen.assign(source_->sculpts.size(), true);
  mask = VertexWeights();
  use_mask = false;
  state_ = State::ready;
  return true;
}

void TransferDialog::back_to_choosing() {
  if (state_ != State::ready && state_ != State::preview) return;
  state_ = State::choosing;
  message_.clear();
  results_.clear();
}

bool TransferDialog::run() {
  if (state_ != State::ready && state_ != State::preview) return false;
  std::vector<int> indices;
  for (int i = 0; i < static_cast<int>(chosen.size()); ++i)
    if (chosen[i]) indices.push_back(i);
  if (indices.empty()) {
    message_ = "choose at least one sculpt to transfer";
    return false;
  }
  TransferRequest request{source_, target_, indices, method,
                          use_mask ? mask : VertexWeights()};
  results_.clear();
  run_sculpts_ = indices;
  message_.clear();
  progress_ = 0;
  state_ = State::running;
  run_ = BackgroundJob<std::vector<Positions>>(
      [this, request](const std::atomic<bool>& cancelled) {
        return runner_(request, [this, &cancelled](double f) {
          progress_ = f;
          return !cancelled.load();
        });
      });
  return true;
}

void TransferDialog::cancel_run() {
  if (state_ == State::running) run_.cancel();
}

void TransferDialog::poll() {
  if (state_ != State::running || !run_.ready()) return;
  const bool cancelled = run_.cancel_requested();
  std::vector<Positions> output;
  std::string error;
  try {
    output = run_.take();
  } catch (const std::exception& e) {
    error = e.what();
  }
  if (cancelled) {
    state_ = State::ready;
    message_ = "transfer cancelled";
    return;
  }
  if (error.empty() && output.size() != run_sculpts_.size())
    error = "transfer returned " + std::to_string(output.size()) + " shapes for " +
            std::to_string(run_sculpts_.size()) + " sculpts";
  if (!error.empty()) {
    state_ = State::ready;
    message_ = error;
    return;
  }
  for (std::size_t k = 0; k < output.size(); ++k)
    results_.push_back({source_->sculpts[run_sculpts_[k]].name, SculptShape(target_->rest, output[k])});
  step = 0;
  state_ = State::preview;
}

int TransferDialog::source_index_of_step() const {
  if (results_.empty()) return -1;
  return run_sculpts_[static_cast<std::size_t>(step)];
}

std::optional<std::pair<Document, std::vector<Sculpt>>> TransferDialog::accept() {
  if (state_ != State::preview || results_.empty()) return std::nullopt;
  state_ = State::done;
  return std::make_pair(*target_, std::move(results_));
}

void TransferDialog::close() {
  run_ = {};  // cancels and joins a run still going, dropping its result
  state_ = State::done;
}

}  // namespace sk::ui
