"""Vector generators: `python -m cgspec.vectors.<area>` rewrites cases/<area>/*.json.

Hand cases are literal data written out by hand in hand_<area>.py (the working in each
case's description or derivation); oracle cases are computed by cgspec.oracle."""
