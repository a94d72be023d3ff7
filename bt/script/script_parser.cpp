#include "bt/script/script_parser.hpp"

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "bt/script/script_lexer.hpp"
#include "bt/script/script_syntax_error.hpp"

namespace talon::bt::script_detail {
namespace {

// Deeper nesting than this is surely a mistake, and would exhaust the stack in recursion.
constexpr int kMaxDepth = 200;
constexpr int kMaxTreeDepth = 1000;

struct BinaryLevel {
  std::string_view text;
  Op op = Op::kAdd;
};

class Parser {
 public:
  Parser(std::string_view code, Blackboard& scope, const ScriptEnums& enums)
      : tokens_(Tokenize(code)), scope_(scope), enums_(enums) {
    program_.code = std::string(code);
    program_.enums = enums;
  }

  Program Run() {
    while (true) {
      while (Peek().kind == TokenKind::kSemicolon)
        Advance();
      if (Peek().kind == TokenKind::kEnd) break;
      program_.statements.push_back(Assignment());
      if (Peek().kind == TokenKind::kSemicolon) continue;
      if (Peek().kind == TokenKind::kEnd) break;
      Fail(Peek(),
           "expected ';' or the end of the script after a statement, found " + Describe(Peek()));
    }
    // Names resolve only once the whole script parsed, so a syntax error leaves no
    // half-created entries behind on the blackboard.
    for (Node& node : program_.nodes) {
      if (node.op == Op::kRead || node.op == Op::kAssign) node.entry = &scope_.Resolve(node.text);
    }
    return std::move(program_);
  }

 private:
  const Token& Peek() const { return tokens_[pos_]; }
  const Token& Advance() {
    const Token& token = tokens_[pos_];
    if (token.kind != TokenKind::kEnd) ++pos_;
    return token;
  }
  bool IsOperator(std::string_view text) const {
    return Peek().kind == TokenKind::kOperator && Peek().text == text;
  }

  [[noreturn]] void Fail(const Token& token, const std::string& message) const {
    throw ScriptSyntaxError(token.column, message);
  }

  // Evaluation recurses once per level of the tree, and `1+1+1+...` parses in a loop into a
  // deep left spine, so the tree's depth is bounded here rather than by the stack at run time.
  std::int32_t Add(Node node) {
    int depth = 0;
    for (const std::int32_t child : {node.lhs, node.rhs, node.third}) {
      if (child >= 0) depth = std::max(depth, node_depth_[child]);
    }
    for (std::int32_t i = 0; i < node.link_count; ++i) {
      depth = std::max(depth, node_depth_[program_.links[node.link_begin + i].operand]);
    }
    if (depth + 1 > kMaxTreeDepth) {
      throw ScriptSyntaxError(node.column, "expression too long: more than " +
                                               std::to_string(kMaxTreeDepth) +
                                               " operators deep; split it into statements");
    }
    node_depth_.push_back(depth + 1);
    program_.nodes.push_back(std::move(node));
    return static_cast<std::int32_t>(program_.nodes.size() - 1);
  }
  std::int32_t AddBinary(Op op, std::int32_t lhs, std::int32_t rhs, int column) {
    Node node;
    node.op = op;
    node.lhs = lhs;
    node.rhs = rhs;
    node.column = column;
    return Add(std::move(node));
  }

  std::int32_t Assignment() {
    const std::int32_t lhs = Ternary();
    static constexpr std::pair<std::string_view, AssignOp> kAssignOps[] = {
        {":=", AssignOp::kCreate},   {"=", AssignOp::kExisting},  {"+=", AssignOp::kAdd},
        {"-=", AssignOp::kSubtract}, {"*=", AssignOp::kMultiply}, {"/=", AssignOp::kDivide},
    };
    for (const auto& [text, op] : kAssignOps) {
      if (!IsOperator(text)) continue;
      const Token& token = Advance();
      Node& target = program_.nodes[lhs];
      if (target.op != Op::kRead) {
        if (op == AssignOp::kExisting) {
          Fail(token, "'=' is assignment and its left side is not a name; did you mean '=='?");
        }
        Fail(token, "the left side of '" + std::string(text) + "' must be a blackboard name");
      }
      Node node;
      node.op = Op::kAssign;
      node.assign_op = op;
      node.text = target.text;
      node.column = target.column;
      ExpectOperand(token);
      if (++depth_ > kMaxDepth) Fail(token, "expression nested too deeply");
      node.rhs = Assignment();
      --depth_;
      return Add(std::move(node));
    }
    return lhs;
  }

  std::int32_t Ternary() {
    if (++depth_ > kMaxDepth) Fail(Peek(), "expression nested too deeply");
    const std::int32_t condition = Binary(0);
    if (!IsOperator("?")) {
      --depth_;
      return condition;
    }
    const Token& question = Advance();
    Node node;
    node.op = Op::kTernary;
    node.column = question.column;
    node.lhs = condition;
    ExpectOperand(question);
    node.rhs = Assignment();  // BT.CPP allows a full expression, even an assignment, here
    if (!IsOperator(":")) {
      Fail(Peek(), "expected ':' to go with the '?' at column " + std::to_string(question.column) +
                       ", found " + Describe(Peek()));
    }
    ExpectOperand(Advance());
    node.third = Ternary();
    --depth_;
    return Add(std::move(node));
  }

  // A missing operand is the most common typo; name the operator it should follow.
  void ExpectOperand(const Token& op) const {
    if (!StartsExpression(Peek())) {
      Fail(Peek(), "expected an expression after '" + std::string(op.text) + "', found " +
                       Describe(Peek()));
    }
  }

  // Left-associative binary levels, loosest first, with BT.CPP 4.10's binding powers:
  // `..` shares a level with `+ -`, `| ^` share one, and all bitwise operators bind
  // tighter than comparisons. Comparisons chain, so Comparison() handles their level.
  static constexpr int kComparisonLevel = 2;
  static constexpr int kUnaryLevel = 7;
  static constexpr std::array<std::array<BinaryLevel, 3>, kUnaryLevel> kLevels = {{
      {{{"||", Op::kOr}}},
      {{{"&&", Op::kAnd}}},
      {},  // comparisons
      {{{"|", Op::kBitOr}, {"^", Op::kBitXor}}},
      {{{"&", Op::kBitAnd}}},
      {{{"+", Op::kAdd}, {"-", Op::kSubtract}, {"..", Op::kConcat}}},
      {{{"*", Op::kMultiply}, {"/", Op::kDivide}}},
  }};

  std::int32_t Binary(int level) {
    if (level == kComparisonLevel) return Comparison();
    if (level == kUnaryLevel) return Unary();
    std::int32_t lhs = Binary(level + 1);
    while (true) {
      const BinaryLevel* match = nullptr;
      for (const BinaryLevel& candidate : kLevels[level]) {
        if (!candidate.text.empty() && IsOperator(candidate.text)) match = &candidate;
      }
      if (match == nullptr) return lhs;
      const Token& token = Advance();
      const std::int32_t rhs = Operand(level + 1, token);
      lhs = AddBinary(match->op, lhs, rhs, token.column);
    }
  }

  std::int32_t Operand(int level, const Token& op) {
    ExpectOperand(op);
    return Binary(level);
  }

  static bool StartsExpression(const Token& token) {
    switch (token.kind) {
      case TokenKind::kInteger:
      case TokenKind::kReal:
      case TokenKind::kString:
      case TokenKind::kName:
      case TokenKind::kTrue:
      case TokenKind::kFalse:
        return true;
      case TokenKind::kOperator:
        return token.text == "(" || token.text == "-" || token.text == "!" || token.text == "~";
      case TokenKind::kSemicolon:
      case TokenKind::kEnd:
        break;
    }
    return false;
  }

  std::int32_t Comparison() {
    static constexpr std::pair<std::string_view, CompareOp> kCompareOps[] = {
        {"==", CompareOp::kEqual},  {"!=", CompareOp::kNotEqual},
        {"<", CompareOp::kLess},    {"<=", CompareOp::kLessEqual},
        {">", CompareOp::kGreater}, {">=", CompareOp::kGreaterEqual},
    };
    const std::int32_t first = Binary(kComparisonLevel + 1);
    std::vector<CompareLink> links;
    int column = 0;
    while (true) {
      const CompareOp* match = nullptr;
      for (const auto& [text, op] : kCompareOps) {
        if (IsOperator(text)) match = &op;
      }
      if (match == nullptr) break;
      const Token& token = Advance();
      if (links.empty()) column = token.column;
      links.push_back({*match, Operand(kComparisonLevel + 1, token), token.column});
    }
    if (links.empty()) return first;
    Node node;
    node.op = Op::kCompare;
    node.lhs = first;
    node.column = column;
    node.link_begin = static_cast<std::int32_t>(program_.links.size());
    node.link_count = static_cast<std::int32_t>(links.size());
    program_.links.insert(program_.links.end(), links.begin(), links.end());
    return Add(std::move(node));
  }

  std::int32_t Unary() {
    if (IsOperator("-") || IsOperator("!") || IsOperator("~")) {
      const Token& token = Advance();
      if (++depth_ > kMaxDepth) Fail(token, "expression nested too deeply");
      Node node;
      node.op = token.text == "-" ? Op::kNegate : token.text == "!" ? Op::kNot : Op::kComplement;
      node.column = token.column;
      ExpectOperand(token);
      node.lhs = Unary();
      --depth_;
      return Add(std::move(node));
    }
    return Primary();
  }

  std::int32_t Primary() {
    const Token& token = Peek();
    Node node;
    node.column = token.column;
    switch (token.kind) {
      case TokenKind::kInteger:
        node.literal = Scalar::Integer(token.integer);
        break;
      case TokenKind::kReal:
        node.literal = Scalar::Real(token.real);
        break;
      case TokenKind::kString:
        node.literal = Scalar::String(std::string(token.text));
        break;
      case TokenKind::kTrue:
      case TokenKind::kFalse:
        node.literal = Scalar::Bool(token.kind == TokenKind::kTrue);
        break;
      case TokenKind::kName:
        return Name(Advance());
      case TokenKind::kOperator:
        if (token.text == "(") return Parenthesised(Advance());
        [[fallthrough]];
      case TokenKind::kSemicolon:
      case TokenKind::kEnd:
        Fail(token, "expected an expression, found " + Describe(token));
    }
    Advance();
    return Add(std::move(node));
  }

  std::int32_t Name(const Token& token) {
    Node node;
    node.column = token.column;
    if (const auto found = enums_.find(token.text); found != enums_.end()) {
      // Enum names shadow blackboard names and read as doubles, as in BT.CPP.
      if (IsAssignment()) {
        Fail(token, "'" + std::string(token.text) + "' is an enum constant and cannot be assigned");
      }
      node.literal = Scalar::Real(static_cast<double>(found->second));
      return Add(std::move(node));
    }
    node.op = Op::kRead;
    node.text = std::string(token.text);
    return Add(std::move(node));
  }

  bool IsAssignment() const {
    return IsOperator(":=") || IsOperator("=") || IsOperator("+=") || IsOperator("-=") ||
           IsOperator("*=") || IsOperator("/=");
  }

  std::int32_t Parenthesised(const Token& open) {
    ExpectOperand(open);
    const std::int32_t inner = Assignment();
    if (!IsOperator(")")) {
      Fail(Peek(), "expected ')' to close the '(' at column " + std::to_string(open.column) +
                       ", found " + Describe(Peek()));
    }
    Advance();
    return inner;
  }

  std::vector<Token> tokens_;
  std::vector<int> node_depth_;  // parallel to program_.nodes
  std::size_t pos_ = 0;
  int depth_ = 0;
  Blackboard& scope_;
  const ScriptEnums& enums_;
  Program program_;
};

}  // namespace

Program Parse(std::string_view code, Blackboard& scope, const ScriptEnums& enums) {
  return Parser(code, scope, enums).Run();
}

}  // namespace talon::bt::script_detail
