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

/// An expression (kind 0) or '(' arguments ')' (kind 1), read by ExpressionReader.
template <int kKind>
struct expression_reader_parser : x3::parser<expression_reader_parser<kKind>> {
  using attribute_type =
      std::conditional_t<kKind == 0, ast::Expression, std::vector<ast::Expression>>;
  template <typename It, typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr& attr) const {
    const ExpressionReader reader(last, x3::get<parse_state_tag>(ctx));
    attribute_type value;
    bool ok;
    if constexpr (kKind == 0)
      ok = reader.Expression(first, value);
    else
      ok = reader.CallArgs(first, value);
    if (ok) Assign(attr, std::move(value));
    return ok;
  }
};

struct identifier_class : annotate_loc {};
struct call_args_class : annotate_loc {};
struct expression_class : annotate_loc {};

const x3::rule<identifier_class, ast::Identifier> identifier = "name";
const x3::rule<call_args_class, std::vector<ast::Expression>> call_args = "argument list";
const expression_type expression = "expression";

const auto identifier_def = identifier_token;
const auto call_args_def = expression_reader_parser<1>{};
const auto expression_def = expression_reader_parser<0>{};

BOOST_SPIRIT_DEFINE(identifier, call_args, expression)

}  // namespace csmp::grammar
