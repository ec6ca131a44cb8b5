"""File schemas as pydantic models, validated against a parsed :class:`YamlDocument`.

A :class:`pydantic.ValidationError` becomes one located line::

    limits file 'ur5_limits.yaml', line 3, column 20: `velocity`, joint 3: must be > 0, got -1.0
"""

from __future__ import annotations

from typing import Any, TypeVar

from pydantic import BaseModel, ValidationError

from ..quoting import short_repr
from .yaml_loader import YamlDocument

__all__ = ["validate_document"]

M = TypeVar("M", bound=BaseModel)

# pydantic error types → our wording (the rule, not pydantic's sentence)
_RULES = {
    "float_type": "must be a number",
    "float_parsing": "must be a number",
    "int_type": "must be an integer",
    "bool_type": "must be true or false",
    "string_type": "must be a string",
    "finite_number": "must be finite",
    "greater_than": "must be > {gt:g}",
    "greater_than_equal": "must be ≥ {ge:g}",
    "less_than": "must be < {lt:g}",
    "list_type": "must be a list",
    "too_short": "must not be empty",
    "dict_type": "must be a mapping",
}


def _where(loc: tuple[Any, ...], index_word: str) -> str:
    text = ""
    for part in loc:
        if isinstance(part, int):
            text += f", {index_word} {part + 1}"
        else:
            text += ("." if text else "") + str(part)
    head, _, tail = text.partition(",")
    return f"`{head}`" + ("," + tail if tail else "") if head else tail.lstrip(", ")


def validate_document(model: type[M], doc: YamlDocument, *, index_word: str = "item", top_hint: str = "") -> M:
    """Validate ``doc.data`` with the pydantic ``model``; the first error becomes one located line.

    Parameters
    ----------
    model : type of pydantic.BaseModel
        The file schema (``extra="forbid"``, strict types).
    doc : YamlDocument
        The parsed file (:func:`~motionstack.io.yaml_loader.read_yaml_file`).
    index_word : str
        How a list index is named, numbered from 1 (``"joint"`` in a limits file).
    top_hint : str
        The file's form, shown when the document is not a mapping at all.

    Returns
    -------
    model
        The validated instance.

    Raises
    ------
    InvalidInput
        ``"<origin>, line L, column C: `field`, <index_word> N: <rule>, got <value>"``, the value
        cut to 80 characters.
    """
    try:
        return model.model_validate({} if doc.data is None else doc.data)
    except ValidationError as exc:
        err = exc.errors()[0]
        loc = tuple(err["loc"])
        kind = err["type"]
        if kind == "extra_forbidden":
            valid = ", ".join(model.model_fields)
            raise doc.error(f"unknown field `{str(loc[-1])[:40]}`; valid fields: {valid}", loc, key=True) from None
        if kind == "model_type" or not loc:
            raise doc.error(f"must be a mapping{' such as ' + top_hint if top_hint else ''}, "
                            f"got {short_repr(err.get('input'))}", loc) from None
        rule = _RULES.get(kind)
        rule = rule.format(**err.get("ctx", {})) if rule else err["msg"][:120]
        raise doc.error(f"{_where(loc, index_word)}: {rule}, got {short_repr(err.get('input'))}", loc) from None
