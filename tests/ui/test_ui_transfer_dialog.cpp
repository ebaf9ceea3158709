// TransferDialog state machine with injected loaders and runner (no files, no solver).
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "core/base/error.h"
#include "core/mesh/primitives.h"
#include "app/ui/transfer_dialog.h"

namespace {

using sk::ui::TransferDialog;
using State = TransferDialog::State;

sk::Document grid(int nx, int sculpts, double lift) {
  sk::Mesh m = sk::make_quad_grid(nx, 2);
  sk::Document d;
  d.topology = m.topology;
  d.rest = m.positions;
  for (int k = 0; k < sculpts; ++k) {
    sk::Positions p = m.positions;
    p.col(2).array() += lift * (k + 1);
    std::string name = "shape";
    name += std::to_string(k);
    d.add_sculpt(name, p);
  }
  return d;
}

// Runner: target rest + the source delta (a stand-in for the real transfer; the dialog only
// routes data).
std::vector<sk::Positions> delta_runner(const sk::ui::TransferRequest& r,
                                        const sk::ui::TransferProgress& progress) {
  std::vector<sk::Positions> out;
  for (std::size_t k = 0; k < r.sculpts.size(); ++k) {
    if (!progress(double(k) / r.sculpts.size())) return {};
    out.push_back(r.target->rest + (r.source->sculpt_positions(r.sculpts[k]) - r.source->rest));
  }
  progress(1.0);
  return out;
}

TransferDialog make_dialog(int target_nx, sk::ui::TransferRunner runner = delta_runner) {
  return TransferDialog([](const std::string&, const std::vector<std::string>&) { return grid(3, 3, 1.0); },
                        [target_nx](const std::string& path) {
                          if (path == "missing.glb") throw sk::Error(path, "cannot open file");
                          return grid(target_nx, 0, 0);
                        },
                        std::move(runner));
}

void wait_for_run(TransferDialog& d) {
  while (d.state() == State::running) {
    d.poll();
    std::this_thread::yield();
  }
}

TEST(UiTransferDialog, HappyPathReachesPreviewAndAccept) {
  TransferDialog d = make_dialog(3);
  d.source_path = "source.glb";
  d.target_path = "target.glb";
  ASSERT_TRUE(d.load()) << d.message();
  EXPECT_EQ(d.state(), State::ready);
  ASSERT_EQ(d.chosen.size(), 3u);
  d.chosen[1] = false;
  ASSERT_TRUE(d.run());
  wait_for_run(d);
  ASSERT_EQ(d.state(), State::preview) << d.message();
  ASSERT_EQ(d.results().size(), 2u);
  EXPECT_EQ(d.results()[0].name, "shape0");
  EXPECT_EQ(d.results()[1].name, "shape2");
  EXPECT_EQ(d.source_index_of_step(), 0);
  d.next();
  EXPECT_EQ(d.source_index_of_step(), 2);
  d.next();
  EXPECT_EQ(d.step, 0);  // wraps
  d.previous();
  EXPECT_EQ(d.step, 1);
  auto accepted = d.accept();
  ASSERT_TRUE(accepted);
  EXPECT_EQ(d.state(), State::done);
  EXPECT_EQ(accepted->second.size(), 2u);
  EXPECT_EQ(accepted->first.rest.rows(), accepted->second[0].shape.vertex_count());
}

TEST(UiTransferDialog, ConnectivityMismatchStaysInChoosingWithMessage) {
  TransferDialog d = make_dialog(4);
  d.source_path = "source.glb";
  d.target_path = "target.glb";
  EXPECT_FALSE(d.load());
  EXPECT_EQ(d.state(), State::choosing);
  // The CLI's wording (core check_same_connectivity): both files and both sizes.
  EXPECT_NE(d.message().find("source.glb: connectivity differs from target.glb"), std::string::npos)
      << d.message();
  EXPECT_NE(d.message().find("12 vertices"), std::string::npos) << d.message();
  EXPECT_NE(d.message().find("15 vertices"), std::string::npos) << d.message();
}

TEST(UiTransferDialog, LoadErrorIsShownAndMissingPathsAreRefused) {
  TransferDialog d = make_dialog(3);
  EXPECT_FALSE(d.load());
  EXPECT_NE(d.message().find("source"), std::string::npos);
  d.source_path = "source.glb";
  d.target_path = "missing.glb";
  EXPECT_FALSE(d.load());
  EXPECT_NE(d.message().find("missing.glb: cannot open file"), std::string::npos) << d.message();
}

TEST(UiTransferDialog, RunNeedsAChosenSculpt) {
  TransferDialog d = make_dialog(3);
  d.source_path = "source.glb";
  d.target_path = "target.glb";
  ASSERT_TRUE(d.load());
  d.chosen.assign(3, false);
  EXPECT_FALSE(d.run());
  EXPECT_EQ(d.state(), State::ready);
}

TEST(UiTransferDialog, CancelReturnsToReadyWithoutResults) {
  std::atomic<bool> started{false};
  TransferDialog d = make_dialog(3, [&](const sk::ui::TransferRequest&, const sk::ui::TransferProgress& p) {
    started = true;
    while (p(0.5)) std::this_thread::yield();  // runs until cancelled
    return std::vector<sk::Positions>{};
  });
  d.source_path = "source.glb";
  d.target_path = "target.glb";
  ASSERT_TRUE(d.load());
  ASSERT_TRUE(d.run());
  while (!started) std::this_thread::yield();
  EXPECT_EQ(d.state(), State::running);
  d.cancel_run();
  wait_for_run(d);
  EXPECT_EQ(d.state(), State::ready);
  EXPECT_EQ(d.message(), "transfer cancelled");
  EXPECT_TRUE(d.results().empty());
}

TEST(UiTransferDialog, RunnerErrorReturnsToReadyWithMessage) {
  TransferDialog d = make_dialog(3, [](const sk::ui::TransferRequest&, const sk::ui::TransferProgress&)
                                        -> std::vector<sk::Positions> {
    throw sk::Error("transfer", "solver failed");
  });
  d.source_path = "source.glb";
  d.target_path = "target.glb";
  ASSERT_TRUE(d.load());
  ASSERT_TRUE(d.run());
  wait_for_run(d);
  EXPECT_EQ(d.state(), State::ready);
  EXPECT_EQ(d.message(), "transfer: solver failed");
}

TEST(UiTransferDialog, OpenDocumentCanBeTheTarget) {
  TransferDialog d = make_dialog(99);  // the target loader would fail the check
  d.source_path = "source.glb";
  d.set_target_document(std::make_shared<sk::Document>(grid(3, 0, 0)));
  ASSERT_TRUE(d.load()) << d.message();
  EXPECT_EQ(d.state(), State::ready);
}

}  // namespace
