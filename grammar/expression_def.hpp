// The FORTRAN expression and a call's argument list as X3 rules, for the statement
// grammar. Both are read by grammar/expression_reader.hpp (recursive descent, one
// function per precedence level; the grammar is written out there and in csmp.ebnf):
// the rules here only hand it the statement's ParseState and take its result, so the
// statement rules see an ordinary X3 rule with the same name, attribute and position
// annotation, and its expectation failures reach the statement rule's error handler.
#pragma once

#include <boost/spirit/home/x3.hpp>

#include "grammar/ast.hpp"
#include "grammar/ast_adapted.hpp"
#include "grammar/common.hpp"
#include "grammar/config.hpp"
#include "grammar/error_handler.hpp"
#include "grammar/expression.hpp"
#include "grammar/expression_reader.hpp"

namespace csmp::grammar {

template <typename T>
using symbols = x3::symbols_parser<boost::spirit::char_encoding::ascii, T>;

/// What an ExpressionReader primitive reads.
enum class Reads { kExpression, kCallArgs, kSubscripts, kAssignment, kAssignmentShape };

template <Reads kWhat>
using reader_attribute = std::conditional_t<
    kWhat == Reads::kExpression, ast::Expression,
    std::conditional_t<kWhat == Reads::kAssignment, ast::Assignment,
                       std::conditional_t<kWhat == Reads::kAssignmentShape, x3::unused_type,
                                          std::vector<ast::Expression>>>>;

/// One construct read by ExpressionReader, as an X3 primitive parser.
template <Reads kWhat>
struct expression_reader_parser : x3::parser<expression_reader_parser<kWhat>> {
  using attribute_type = reader_attribute<kWhat>;
  static bool const has_attribute = kWhat != Reads::kAssignmentShape;
  template <typename It, typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr& attr) const {
    const ExpressionReader reader(last, x3::get<parse_state_tag>(ctx));
    if constexpr (kWhat == Reads::kAssignmentShape) {
      return reader.AssignmentShape(first);
    } else {
      attribute_type value;
      bool ok;
      if constexpr (kWhat == Reads::kExpression)
        ok = reader.Expression(first, value);
      else if constexpr (kWhat == Reads::kCallArgs)
        ok = reader.CallArgs(first, value);
      else if constexpr (kWhat == Reads::kSubscripts)
        ok = reader.Subscripts(first, value);
      else
        ok = reader.Assignment(first, value);
      if (ok) Assign(attr, std::move(value));
      return ok;
    }
  }
};

struct identifier_class : annotate_loc {};
struct call_args_class : annotate_loc {};
struct expression_class : annotate_loc {};

const x3::rule<identifier_class, ast::Identifier> identifier = "name";
const x3::rule<call_args_class, std::vector<ast::Expression>> call_args = "argument list";
const expression_type expression = "expression";

const auto identifier_def = identifier_token;
const auto call_args_def = expression_reader_parser<Reads::kCallArgs>{};
const auto expression_def = expression_reader_parser<Reads::kExpression>{};

BOOST_SPIRIT_DEFINE(identifier, call_args, expression)

}  // namespace csmp::grammar
