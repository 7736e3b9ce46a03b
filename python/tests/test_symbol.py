"""The Symbol API: constructors, accessors, printing, order and hashing, as clingo's
documentation and clingo 5.8 give them."""

import pytest


def test_constructors_and_accessors(clingo):
    f = clingo.Function("f", [clingo.Number(1), clingo.String("s")], False)
    assert f.type == clingo.SymbolType.Function
    assert f.name == "f"
    assert f.arguments == [clingo.Number(1), clingo.String("s")]
    assert f.positive is False and f.negative is True
    assert clingo.Number(-7).number == -7
    assert clingo.String("a b").string == "a b"
    assert clingo.Function("c").arguments == []
    assert clingo.Tuple_([clingo.Number(1)]).name == ""
    assert clingo.Infimum.type == clingo.SymbolType.Infimum
    assert clingo.Supremum.type == clingo.SymbolType.Supremum
    assert clingo.String("x").type == clingo.SymbolType.String
    assert clingo.Number(3).type == clingo.SymbolType.Number


def test_accessors_of_the_wrong_type_raise(clingo):
    with pytest.raises(RuntimeError):
        clingo.Number(1).name
    with pytest.raises(RuntimeError):
        clingo.Function("a").number
    with pytest.raises(RuntimeError):
        clingo.Function("a").string
    with pytest.raises(RuntimeError):
        clingo.String("a").arguments


def test_printing(clingo):
    F, N, S = clingo.Function, clingo.Number, clingo.String
    s = F("f", [N(1), S('a"b\\c\nd'), F("g", [], False), clingo.Tuple_([N(2)]),
                clingo.Tuple_([]), clingo.Infimum, clingo.Supremum])
    assert str(s) == 'f(1,"a\\"b\\\\c\\nd",-g,(2,),(),#inf,#sup)'
    assert str(F("a", [N(1)], False)) == "-a(1)"
    assert str(clingo.Tuple_([N(1), N(2)])) == "(1,2)"
    assert str(N(-3)) == "-3"


def test_repr(clingo):
    F, N = clingo.Function, clingo.Number
    assert repr(F("f", [N(1)])) == "Function('f', [Number(1)], True)"
    assert repr(clingo.String("x")) == "String('x')"
    assert repr(clingo.Infimum) == "Infimum"
    assert repr(clingo.Supremum) == "Supremum"
    assert repr(clingo.Tuple_([N(1), N(2)])) == "Function('', [Number(1), Number(2)], True)"


def test_order_is_clingos(clingo):
    F, N, S = clingo.Function, clingo.Number, clingo.String
    # #inf < numbers < constants < -constants < strings < functions (by arity, then
    # name, then arguments) < -functions < #sup.
    expected = [clingo.Infimum, N(-3), N(2), F("a"), F("b"), F("a", [], False), S("a"),
                S("z"), clingo.Tuple_([N(1)]), F("a", [N(1)]), F("a", [N(2)]),
                F("b", [N(0)]), F("a", [N(1), N(1)]), F("a", [N(1)], False),
                clingo.Supremum]
    shuffled = expected[::-1][1:] + expected[-1:]
    assert sorted(shuffled) == expected
    assert N(1) < N(2) and N(2) > N(1) and N(1) <= N(1) and N(1) >= N(1)
    with pytest.raises(TypeError):
        F("a") < 3


def test_equality_and_hashing(clingo):
    F, N = clingo.Function, clingo.Number
    a = F("f", [N(1), F("g", [N(2)])])
    b = F("f", [N(1), F("g", [N(2)])])
    assert a == b and hash(a) == hash(b)
    assert a != F("f", [N(1)])
    assert len({a, b, F("h")}) == 2
    assert (F("a") == 3) is False
    assert {a: 1}[b] == 1


def test_match(clingo):
    f = clingo.Function("f", [clingo.Number(1)])
    assert f.match("f", 1)
    assert not f.match("f", 2)
    assert not f.match("f", 1, False)
    assert clingo.Function("f", [clingo.Number(1)], False).match("f", 1, False)


def test_numbers_are_32_bit(clingo):
    assert clingo.Number(2**31 - 1).number == 2**31 - 1
    with pytest.raises(OverflowError):
        clingo.Number(2**40)


def test_parse_term(clingo):
    F, N, S = clingo.Function, clingo.Number, clingo.String
    assert clingo.parse_term("f(1,\"s\",-a)") == F("f", [N(1), S("s"), F("a", [], False)])
    assert clingo.parse_term("1+2") == N(3)
    assert clingo.parse_term("f(1+2,(a,b))") == F("f", [N(3), clingo.Tuple_([F("a"), F("b")])])
    assert clingo.parse_term("#sup") == clingo.Supremum
    assert clingo.parse_term("(1,)") == clingo.Tuple_([N(1)])
    assert clingo.parse_term("-(1,2)") == F("", [N(1), N(2)], False)
    for bad in ["f(", "f(X)", "1/0", "a b"]:
        with pytest.raises(RuntimeError):
            clingo.parse_term(bad)


def test_symbol_type_is_an_ordered_enum(clingo):
    T = clingo.SymbolType
    assert T.Number < T.String < T.Function < T.Supremum
    assert T.Number.value == 1 and str(T.Function) == "SymbolType.Function"
    assert {m.name for m in T} == {"Infimum", "Number", "String", "Function", "Supremum"}
