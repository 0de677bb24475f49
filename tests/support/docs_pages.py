"""docs/ pages as tests read them: a page's section, and numbers as the pages print them, so that a test can
find a measured number in a page."""
import math

SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def power_of_ten(x):
    """10⁻⁴ for 1e-4 (x must be a power of ten)."""
    exponent = round(math.log10(x))
    if not math.isclose(x, 10.0 ** exponent, rel_tol=1e-12):
        raise ValueError(f"{x} is not a power of ten")
    return "10" + str(exponent).translate(SUPERSCRIPT)


def scientific(x, figures=2):
    """x to `figures` significant figures, e.g. 1.0·10⁻⁴ (a true minus sign for negative x)."""
    mantissa, exponent = f"{x:.{figures - 1}e}".split("e")
    return f"{mantissa.replace('-', '−')}·10" + str(int(exponent)).translate(SUPERSCRIPT)


def section(page, heading):
    """The text of `page` from its level-2 heading that starts with `heading` to the next such heading."""
    start = page.index("\n## " + heading) + 1
    end = page.find("\n## ", start)
    return page[start:end if end >= 0 else len(page)]
