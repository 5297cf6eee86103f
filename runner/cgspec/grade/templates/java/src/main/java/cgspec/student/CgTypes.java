// The spec's value types (spec/numerics.md), the two ways an op says no, and helpers to
// build results. Do not edit.
package cgspec.student;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

public final class CgTypes {
    private CgTypes() {}

    /** [x, y] */
    public record Point(double x, double y) {}

    /** [x, y, z] */
    public record Vec3(double x, double y, double z) {}

    /** A window or viewport {"xmin", "ymin", "xmax", "ymax"} (y up: top is ymax). */
    public record Window(double xmin, double ymin, double xmax, double ymax) {}

    /** {"width", "height", "channels", "maxval", "pixels"}: pixels flat, row-major, row 0 at the top. */
    public record Image(long width, long height, long channels, long maxval, long[] pixels) {}

    /** Throw (the stubs do) for an op you have not implemented: the runner reports unsupported. */
    public static final class Unsupported extends RuntimeException {
        public Unsupported(String op) { super("unsupported: " + op); }
    }

    /** Throw for the errors the spec defines: new SpecError("invalid_argument", "why"), and for
     *  malformed PPM data new SpecError("malformed", "why", "bad_magic"). */
    public static final class SpecError extends RuntimeException {
        public final String code;
        public final String detail;
        public SpecError(String code, String message) { this(code, message, null); }
        public SpecError(String code, String message, String detail) {
            super(message);
            this.code = code;
            this.detail = detail;
        }
    }

    /** Results are JSON values (Jackson's JsonNode); build them with these. */
    public static final JsonNodeFactory JSON = JsonNodeFactory.instance;

    /** A double as JSON: non-finite values become "NaN", "Infinity", "-Infinity"; -0.0 keeps its sign. */
    public static JsonNode num(double x) {
        if (Double.isNaN(x)) return JSON.textNode("NaN");
        if (Double.isInfinite(x)) return JSON.textNode(x > 0 ? "Infinity" : "-Infinity");
        return JSON.numberNode(x);
    }

    public static JsonNode integer(long x) { return JSON.numberNode(x); }

    public static JsonNode text(String s) { return JSON.textNode(s); }

    public static JsonNode bool(boolean b) { return JSON.booleanNode(b); }

    public static JsonNode point(Point p) { return JSON.arrayNode().add(num(p.x())).add(num(p.y())); }

    public static JsonNode vec3(Vec3 v) { return JSON.arrayNode().add(num(v.x())).add(num(v.y())).add(num(v.z())); }

    public static ArrayNode array() { return JSON.arrayNode(); }

    public static ObjectNode object() { return JSON.objectNode(); }
}
