"""Python-side types of the aspire module: clingo's enumerations (``OrderedEnum``
subclasses with clingo's values) and the sequence ``Model.symbols`` returns (a list
whose ``str`` prints the symbols as clingo does)."""

import enum


class OrderedEnum(enum.Enum):
    """An enumeration whose members compare by value, as clingo's."""

    def __ge__(self, other):
        if self.__class__ is other.__class__:
            return self.value >= other.value
        return NotImplemented

    def __gt__(self, other):
        if self.__class__ is other.__class__:
            return self.value > other.value
        return NotImplemented

    def __le__(self, other):
        if self.__class__ is other.__class__:
            return self.value <= other.value
        return NotImplemented

    def __lt__(self, other):
        if self.__class__ is other.__class__:
            return self.value < other.value
        return NotImplemented


class SymbolType(OrderedEnum):
    """The type of a symbol."""

    Function = 5
    Infimum = 0
    Number = 1
    String = 4
    Supremum = 7


class ModelType(OrderedEnum):
    """What a model stands for."""

    BraveConsequences = 1
    CautiousConsequences = 2
    StableModel = 0


class TruthValue(OrderedEnum):
    """The value of an external atom."""

    False_ = 2
    Free = 0
    Release = 3
    True_ = 1


class MessageCode(OrderedEnum):
    """The kind of a message passed to a logger."""

    AtomUndefined = 2
    FileIncluded = 3
    GlobalVariable = 5
    OperationUndefined = 0
    Other = 6
    RuntimeError = 1
    VariableUnbounded = 4


class SymbolSequence(list):
    """The symbols of a model: a list whose ``str`` is ``[a, b(1)]``, as clingo's."""

    def __str__(self):
        return "[" + ", ".join(str(s) for s in self) + "]"
