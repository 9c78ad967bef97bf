#include "ast_checker.h"

#include <map>
#include <set>

namespace p9 {
namespace {

using glslang::TIntermAggregate;
using glslang::TIntermBinary;
using glslang::TIntermLoop;
using glslang::TIntermUnary;
using glslang::TVisit;

bool IsBitwise(glslang::TOperator op) {
  switch (op) {
    case glslang::EOpAnd: case glslang::EOpInclusiveOr: case glslang::EOpExclusiveOr:
    case glslang::EOpLeftShift: case glslang::EOpRightShift: case glslang::EOpAndAssign:
    case glslang::EOpInclusiveOrAssign: case glslang::EOpExclusiveOrAssign:
    case glslang::EOpLeftShiftAssign: case glslang::EOpRightShiftAssign: case glslang::EOpBitwiseNot:
      return true;
    default: return false;
  }
}

bool IsDerivative(glslang::TOperator op) { return op >= glslang::EOpDPdx && op <= glslang::EOpFwidthCoarse; }

class Checker : public glslang::TIntermTraverser {
 public:
  Checker(const ProfileLimits& limits, const std::string& file, std::vector<ShaderDiagnostic>* out)
      : TIntermTraverser(true, false, true), limits_(limits), file_(file), out_(out) {}

  AstFacts Finish() {
    FlattenCalls("main(");
    return std::move(facts_);
  }

  bool visitAggregate(TVisit visit, TIntermAggregate* node) override {
    if (visit != glslang::EvPreVisit) return true;
    switch (node->getOp()) {
      case glslang::EOpLinkerObjects: return false;  // declarations, not uses (budget.cpp counts them)
      case glslang::EOpFunction:
        function_ = node->getName().c_str();
        if (function_ == "main(") facts_.main_line = node->getLoc().line, facts_.main_column = node->getLoc().column;
        break;
      case glslang::EOpSequence: RecordEarlierStatements(node); break;
      case glslang::EOpFunctionCall: events_[function_].push_back({false, 0, node->getName().c_str()}); break;
      default: CheckBuiltinCall(node->getOp(), node->getLoc()); break;
    }
    return true;
  }

  bool visitUnary(TVisit visit, TIntermUnary* node) override {
    if (visit == glslang::EvPreVisit) CheckBuiltinCall(node->getOp(), node->getLoc());
    return true;
  }

  bool visitBinary(TVisit visit, TIntermBinary* node) override {
    if (visit != glslang::EvPreVisit) return true;
    if (IsBitwise(node->getOp())) CheckBuiltinCall(node->getOp(), node->getLoc());
    if (node->getOp() == glslang::EOpIndexIndirect) NoteIndexing(node);
    return true;
  }

  void visitSymbol(glslang::TIntermSymbol* node) override {
    const auto builtin = node->getQualifier().builtIn;
    if (builtin == glslang::EbvVertexId || builtin == glslang::EbvInstanceId || builtin == glslang::EbvVertexIndex ||
        builtin == glslang::EbvInstanceIndex) {
      ReportOnce(node->getId(), Rule::kVertexInstanceId, node->getLoc(),
                 std::string("'") + node->getName().c_str() + "' has no Direct3D 9 equivalent");
    }
    if (node->getType().isImage()) {
      ReportOnce(node->getId(), Rule::kImages, node->getLoc(),
                 std::string("image '") + node->getName().c_str() + "' has no Direct3D 9 equivalent");
    }
  }

  bool visitSelection(TVisit visit, glslang::TIntermSelection* node) override {
    if (visit == glslang::EvPreVisit) {
      dynamic_conditions_ += node->getCondition()->getAsConstantUnion() ? 0 : 1;
    } else if (visit == glslang::EvPostVisit) {
      dynamic_conditions_ -= node->getCondition()->getAsConstantUnion() ? 0 : 1;
    }
    return true;
  }

  bool visitBranch(TVisit visit, glslang::TIntermBranch* node) override {
    const bool in_loop = !stack_.empty();
    const bool early_exit = node->getFlowOp() == glslang::EOpBreak || node->getFlowOp() == glslang::EOpContinue;
    if (visit == glslang::EvPreVisit && in_loop && early_exit &&
        dynamic_conditions_ > stack_.back().dynamic_conditions_outside && !limits_.dynamic_flow_control) {
      Report(Rule::kDynamicFlowControl, node->getLoc(),
             std::string(node->getFlowOp() == glslang::EOpBreak ? "'break'" : "'continue'") +
                 " under a run-time condition needs dynamic flow control, which " + std::string(limits_.name) +
                 " lacks");
    }
    return true;
  }

  bool visitLoop(TVisit visit, TIntermLoop* node) override {
    if (visit == glslang::EvPreVisit) EnterLoop(node);
    if (visit == glslang::EvPostVisit) LeaveLoop();
    return true;
  }

 private:
  struct Frame {
    std::size_t index;
    int max_child_stay_depth = 0;
    int dynamic_conditions_outside = 0;
  };
  struct Event {
    bool is_loop;
    std::size_t loop;
    std::string callee;
  };

  void Report(Rule rule, const glslang::TSourceLoc& loc, std::string message, ShaderSeverity severity = ShaderSeverity::kError) {
    if (out_ == nullptr) return;
    out_->push_back({LocFile(loc, file_), loc.line, loc.column > 0 ? loc.column : 1, severity, rule, std::move(message)});
  }

  void ReportOnce(long long id, Rule rule, const glslang::TSourceLoc& loc, std::string message) {
    if (reported_.insert({id, rule}).second) Report(rule, loc, std::move(message));
  }

  void CheckBuiltinCall(glslang::TOperator op, const glslang::TSourceLoc& loc) {
    if (IsBitwise(op)) {
      Report(Rule::kBitwise, loc, "integer bitwise operators and shifts are not available before Direct3D 10");
    } else if (op == glslang::EOpTextureFetch || op == glslang::EOpTextureFetchOffset || op == glslang::EOpSparseTextureFetch ||
               op == glslang::EOpSparseTextureFetchOffset) {
      Report(Rule::kTexelFetch, loc, "texelFetch (integer texel load) is not available before Direct3D 10");
    } else if (op == glslang::EOpTextureQuerySize || op == glslang::EOpTextureQueryLevels ||
               op == glslang::EOpTextureQuerySamples || op == glslang::EOpImageQuerySize) {
      Report(Rule::kTextureSize, loc, "texture size queries are not available before Direct3D 10");
    } else if ((op >= glslang::EOpTextureGather && op <= glslang::EOpTextureGatherOffsets) ||
               (op >= glslang::EOpSparseTextureGather && op <= glslang::EOpSparseTextureGatherOffsets)) {
      Report(Rule::kTextureGather, loc, "textureGather is not available before Direct3D 10.1");
    } else if (op > glslang::EOpImageGuardBegin && op < glslang::EOpImageGuardEnd) {
      Report(Rule::kImages, loc, "image load/store is not available before Direct3D 11");
    } else if (IsDerivative(op) && limits_.stage == ShaderStage::kVertex) {
      Report(Rule::kVertexDerivatives, loc, "derivatives do not exist in a vertex shader");
    }
  }

  // For `for (init; ...)` glslang emits Sequence{init, loop}; the statements before a loop in
  // its sequence hold its counter's initial value.
  void RecordEarlierStatements(TIntermAggregate* node) {
    auto& seq = node->getSequence();
    for (std::size_t i = 0; i < seq.size(); ++i) {
      if (TIntermLoop* loop = seq[i]->getAsLoopNode()) earlier_[loop].assign(seq.begin(), seq.begin() + static_cast<long>(i));
    }
  }

  void NoteIndexing(TIntermBinary* node) {
    const glslang::TType& base = node->getLeft()->getType();
    const bool constant_file = base.getQualifier().isUniformOrBuffer() || base.getBasicType() == glslang::EbtSampler;
    if (!constant_file || limits_.stage != ShaderStage::kPixel) return;
    // ps registers cannot be indexed at run time: fxc unrolls the loops whose counters index them.
    for (Frame& frame : stack_) {
      AstLoop& loop = facts_.loops[frame.index];
      if (loop.trip.counter_id >= 0 && ReadsVariable(node->getRight(), loop.trip.counter_id)) loop.indexes_constants = true;
    }
  }

  static bool ReadsVariable(TIntermNode* node, long long id) {
    struct Finder : glslang::TIntermTraverser {
      long long id;
      bool found = false;
      explicit Finder(long long target) : id(target) {}
      void visitSymbol(glslang::TIntermSymbol* symbol) override { found = found || symbol->getId() == id; }
    } finder(id);
    node->traverse(&finder);
    return finder.found;
  }

  void EnterLoop(TIntermLoop* node) {
    AstLoop loop;
    loop.node = node;
    loop.trip = ComputeTripCount(node, earlier_[node]);
    loop.depth = static_cast<int>(stack_.size()) + 1;
    ReportTripCount(loop);
    facts_.loops.push_back(loop);
    stack_.push_back({facts_.loops.size() - 1, 0, dynamic_conditions_});
    events_[function_].push_back({true, facts_.loops.size() - 1, {}});
  }

  void ReportTripCount(const AstLoop& loop) {
    const glslang::TSourceLoc& loc = loop.node->getLoc();
    if (loop.trip.status == TripStatus::kUnknown) {
      Report(Rule::kTripCountUnknown, loc, "cannot determine the trip count: " + loop.trip.reason +
                                               "; fxc treats such a loop as unbounded");
    } else if (loop.trip.status == TripStatus::kNeverEnds) {
      Report(Rule::kLoopNeverEnds, loc, "loop does not terminate: " + loop.trip.reason);
    }
  }

  void LeaveLoop() {
    Frame frame = stack_.back();
    stack_.pop_back();
    AstLoop& loop = facts_.loops[frame.index];
    const bool known = loop.trip.status == TripStatus::kKnown;
    const bool too_long = known && loop.trip.count > limits_.max_loop_iterations;
    loop.unrolled = !limits_.loops_stay_loops || too_long || loop.indexes_constants || !known;
    if (too_long && limits_.loops_stay_loops) {
      Report(Rule::kLoopForcedUnroll, loop.node->getLoc(),
             "loop runs " + std::to_string(loop.trip.count) + " times, more than " +
                 std::to_string(limits_.max_loop_iterations) + "; fxc forces it to unroll",
             ShaderSeverity::kWarning);
    }
    const int stay_depth = frame.max_child_stay_depth + (loop.unrolled ? 0 : 1);
    if (!loop.unrolled && stay_depth > limits_.max_loop_nesting && frame.max_child_stay_depth <= limits_.max_loop_nesting) {
      Report(Rule::kLoopNesting, loop.node->getLoc(),
             "loops nest " + std::to_string(stay_depth) + " deep; " + std::string(limits_.name) + " allows " +
                 std::to_string(limits_.max_loop_nesting));
    }
    if (!stack_.empty()) stack_.back().max_child_stay_depth = std::max(stack_.back().max_child_stay_depth, stay_depth);
  }

  // Lays the loops out as full inlining does: main's body in order, callees at their call sites.
  void FlattenCalls(const std::string& function) {
    if (!visiting_.insert(function).second) return;  // GLSL forbids recursion; be safe anyway
    for (const Event& event : events_[function]) {
      if (event.is_loop) facts_.call_order.push_back(event.loop);
      else FlattenCalls(event.callee);
    }
    visiting_.erase(function);
  }

  const ProfileLimits& limits_;
  const std::string& file_;
  std::vector<ShaderDiagnostic>* out_;
  AstFacts facts_;
  std::vector<Frame> stack_;
  std::map<TIntermLoop*, std::vector<TIntermNode*>> earlier_;
  std::map<std::string, std::vector<Event>> events_;
  std::set<std::string> visiting_;
  std::set<std::pair<long long, Rule>> reported_;
  std::string function_;
  int dynamic_conditions_ = 0;
};

}  // namespace

AstFacts CheckAst(TIntermNode* root, const ProfileLimits& limits, const std::string& file,
                  std::vector<ShaderDiagnostic>* diagnostics) {
  Checker checker(limits, file, diagnostics);
  if (root != nullptr) root->traverse(&checker);
  return checker.Finish();
}

void MarkUnrolledLoops(const AstFacts& facts) {
  for (const AstLoop& loop : facts.loops) {
    if (loop.unrolled) loop.node->setUnroll();
  }
}

}  // namespace p9
