#include "kernels/kernel_registry.hpp"

#include "common/errors.hpp"
#include "kernels/composite_kernels.hpp"
#include "kernels/constant_kernels.hpp"
#include "kernels/distance_kernels.hpp"
#include "kernels/kernel_spec_lexer.hpp"

namespace ilosa::kernels {
namespace {

// A preset's factory returns the spec it stands for.
KernelPresetRegistry& preset_registry() {
  static KernelPresetRegistry registry("kernel preset", [](KernelPresetRegistry& r) {
    r.add("ilosa", "the reference attractor kernel: const*rbf(ard)+white, l in [0.025, 0.2] m",
          [] { return std::string(kIlosaPresetSpec); });
    // The attractor kernel of the authors' later public code (ILoSA.py of the TERI project,
    // 2022): the reference form with ℓ ∈ [0.025, 0.1] m instead of [0.025, 0.2] m. On the
    // 25–30 cm paths of the paper's tasks every trained reference kernel sits on ℓ = 0.2 m,
    // so the bound, not the data, sets how far a correction reaches (docs/experiments.md).
    r.add("ilosa-2022", "the authors' 2022 attractor kernel: the reference with l <= 0.1 m", [] {
      return std::string(
          "const(value=0.01,bounds=[0.0005,0.04])*rbf(ard,length_scale=0.1,bounds=[0.025,0.1])"
          "+white(noise=0.00025,bounds=[0.0001,0.0005])");
    });
    // The null-space GP of the reference code: the same form, ℓ ∈ [0.025, 0.1] m.
    r.add("ilosa-nullspace", "the reference null-space kernel: l = 0.05 m in [0.025, 0.1] m", [] {
      return std::string(
          "const(value=0.01,bounds=[0.0005,0.04])*rbf(ard,length_scale=0.05,bounds=[0.025,0.1])"
          "+white(noise=0.00025,bounds=[0.0001,0.0005])");
    });
  });
  return registry;
}

std::string known_names() {
  std::string out;
  for (const auto& name : kernel_names()) out += (out.empty() ? "" : ", ") + name;
  out += "; presets: ";
  bool first = true;
  for (const auto& name : kernel_preset_names()) {
    out += (first ? "" : ", ") + name;
    first = false;
  }
  return out;
}

/// Recursive-descent parser over the tokens of one spec.
class Parser {
 public:
  explicit Parser(const std::string& spec) : lexer_(spec), spec_(spec) {
    require(spec.size() <= kMaxKernelSpecLength, "kernel spec '", spec.substr(0, 40), "…' of ",
            spec.size(), " characters is longer than the limit of ", kMaxKernelSpecLength);
  }

  std::unique_ptr<Kernel> parse_all() {
    auto kernel = parse_sum();
    const Token& end = lexer_.peek();
    if (end.kind != TokenKind::kEnd) fail(end, "expected '+', '*' or the end of the spec");
    return kernel;
  }

 private:
  [[noreturn]] void fail(const Token& at, const std::string& what) const {
    throw InvalidInput(detail::concat("kernel spec '", shown_spec(), "': ", what, " at position ",
                                      at.position + 1, " (found ", describe(at), ")"));
  }

  /// The spec as messages show it: a crafted one can be thousands of characters long.
  std::string shown_spec() const {
    constexpr std::size_t kShown = 160;
    return spec_.size() <= kShown ? spec_ : spec_.substr(0, kShown) + "…";
  }

  std::unique_ptr<Kernel> parse_sum() {
    auto left = parse_product();
    while (lexer_.peek().kind == TokenKind::kPlus) {
      lexer_.next();
      left = std::make_unique<SumKernel>(std::move(left), parse_product());
    }
    return left;
  }

  std::unique_ptr<Kernel> parse_product() {
    auto left = parse_factor();
    while (lexer_.peek().kind == TokenKind::kStar) {
      lexer_.next();
      left = std::make_unique<ProductKernel>(std::move(left), parse_factor());
    }
    return left;
  }

  std::unique_ptr<Kernel> parse_factor() {
    const Token token = lexer_.next();
    if (token.kind == TokenKind::kOpenParen) {
      if (++depth_ > kMaxKernelSpecNesting) {
        fail(token,
             detail::concat("parentheses nested deeper than the limit of ", kMaxKernelSpecNesting));
      }
      auto inner = parse_sum();
      expect(TokenKind::kCloseParen, "expected ')'");
      --depth_;
      return inner;
    }
    if (token.kind != TokenKind::kName) fail(token, "expected a kernel name or '('");
    if (++terms_ > kMaxKernelSpecTerms) {
      fail(token, detail::concat("more kernels than the limit of ", kMaxKernelSpecTerms));
    }
    const bool is_kernel = kernel_registry().contains(token.text);
    if (!is_kernel && !preset_registry().contains(token.text)) {
      fail(token, "unknown kernel '" + token.text + "'; known kernels: " + known_names());
    }
    if (!is_kernel) {
      if (lexer_.peek().kind == TokenKind::kOpenParen) {
        fail(lexer_.peek(), "the preset '" + token.text + "' takes no arguments");
      }
      return Parser(preset_registry().make(token.text)).parse_all();
    }
    KernelArguments args(token.text, token.position + 1);
    if (lexer_.peek().kind == TokenKind::kOpenParen) {
      lexer_.next();
      parse_arguments(args);
    }
    try {
      return kernel_registry().make(token.text, args);
    } catch (const InvalidInput& e) {
      throw InvalidInput(detail::concat("kernel spec '", shown_spec(), "': ", e.what(),
                                        " (kernel at position ", token.position + 1, ")"));
    }
  }

  void parse_arguments(KernelArguments& args) {
    if (lexer_.peek().kind == TokenKind::kCloseParen) {
      lexer_.next();
      return;
    }
    while (true) {
      const Token name = lexer_.next();
      if (name.kind != TokenKind::kName) fail(name, "expected an argument name");
      if (lexer_.peek().kind == TokenKind::kEquals) {
        lexer_.next();
        args.add_value(name.text, parse_value(), name.position + 1);
      } else {
        args.add_flag(name.text, name.position + 1);
      }
      const Token separator = lexer_.next();
      if (separator.kind == TokenKind::kCloseParen) return;
      if (separator.kind != TokenKind::kComma) fail(separator, "expected ',' or ')'");
    }
  }

  std::vector<double> parse_value() {
    const Token token = lexer_.next();
    if (token.kind == TokenKind::kNumber) return {token.number};
    if (token.kind != TokenKind::kOpenBracket) fail(token, "expected a number or '['");
    std::vector<double> values;
    while (true) {
      const Token number = lexer_.next();
      if (number.kind != TokenKind::kNumber) fail(number, "expected a number");
      values.push_back(number.number);
      if (values.size() > kMaxKernelSpecValues) {
        fail(number,
             detail::concat("more values in one list than the limit of ", kMaxKernelSpecValues));
      }
      const Token separator = lexer_.next();
      if (separator.kind == TokenKind::kCloseBracket) return values;
      if (separator.kind != TokenKind::kComma) fail(separator, "expected ',' or ']'");
    }
  }

  void expect(TokenKind kind, const std::string& what) {
    const Token token = lexer_.next();
    if (token.kind != kind) fail(token, what);
  }

  Lexer lexer_;
  std::string spec_;
  int depth_ = 0;  ///< parentheses open at the current token
  int terms_ = 0;  ///< kernel names read so far
};

}  // namespace

std::unique_ptr<Kernel> make_kernel(const std::string& spec) { return Parser(spec).parse_all(); }

KernelRegistry& kernel_registry() {
  static KernelRegistry registry("kernel", [](KernelRegistry& r) {
    r.add("const", "a constant c (scales a product: const*rbf)", make_const);
    r.add("matern32", "Matern nu = 3/2 of the scaled distance (isotropic or ard)", make_matern32);
    r.add("matern52", "Matern nu = 5/2 of the scaled distance (isotropic or ard)", make_matern52);
    r.add("rbf", "squared exponential exp(-r^2/2) (isotropic or ard)", make_rbf);
    r.add("rq", "rational quadratic (1 + r^2/(2 alpha))^-alpha", make_rq);
    r.add("wendland", "Wendland's compactly supported C2 kernel; length_scale = support radius",
          make_wendland);
    r.add("white", "white noise on the diagonal, by sample index", make_white);
  });
  return registry;
}

std::vector<std::string> kernel_names() { return kernel_registry().names(); }

std::vector<std::string> kernel_preset_names() { return preset_registry().names(); }

std::string kernel_preset_spec(const std::string& name) {
  require(preset_registry().contains(name), "unknown kernel preset '", name, "'");
  return preset_registry().make(name);
}

void register_kernel(const std::string& name, const std::string& description,
                     KernelFactory factory) {
  require(!preset_registry().contains(name), "kernel name '", name,
          "' is already registered (as a preset)");
  kernel_registry().add(name, description, std::move(factory));
}

std::string kernel_help() {
  std::string out = "kernels:";
  for (const auto& name : kernel_names())
    out += "\n  " + name + ": " + kernel_registry().description(name);
  out += "\npresets:";
  for (const auto& name : kernel_preset_names())
    out += "\n  " + name + ": " + preset_registry().description(name);
  return out;
}

}  // namespace ilosa::kernels
