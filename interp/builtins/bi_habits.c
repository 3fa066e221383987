/* bi_habits: what a name from p5.js, Processing or C is called here.
 *
 * Students bring names from the tools they know. A name gfxlab does not
 * have gets, instead of only "did you mean", the gfxlab way to write it
 * (resolve.c asks bi_habit_hint when a name is undefined). Names gfxlab
 * does have with another meaning (stroke, circle's radius, ...) are
 * handled by those builtins and documented in docs/language.md. */
#include "builtins.h"

#include <string.h>

static const struct {
    const char *name;
    const char *hint;
} habits[] = {
    /* p5.js and Processing */
    {"rect", "p5's rect(x, y, w, h) is rectangle(x, y, x + w, y + h) here, an outline; "
             "bar(x, y, x + w, y + h) fills it"},
    {"square", "p5's square(x, y, s) is rectangle(x, y, x + s, y + s) here, an outline; "
               "bar(...) fills it"},
    {"point", "p5's point(x, y) is putpixel(x, y) here"},
    {"triangle", "p5's triangle(x1, y1, x2, y2, x3, y3) is polygon([(x1, y1), (x2, y2), "
                 "(x3, y3)]) here, polygon(..., fill: true) filled"},
    {"quad", "p5's quad(x1, y1, ..., x4, y4) is polygon([(x1, y1), ..., (x4, y4)]) here, "
             "polygon(..., fill: true) filled"},
    {"stroke_weight", "p5's strokeWeight(n) is linewidth(n) here"},
    {"strokeWeight", "p5's strokeWeight(n) is linewidth(n) here"},
    {"no_fill", "outlines (circle, rectangle, ellipse, polygon) are never filled here; the "
                "filled shapes are bar, fillellipse, fillpoly and polygon(points, fill: true)"},
    {"noFill", "outlines (circle, rectangle, ellipse, polygon) are never filled here; the "
               "filled shapes are bar, fillellipse, fillpoly and polygon(points, fill: true)"},
    {"no_stroke", "bar(...) and polygon(points, fill: true) fill without an outline here"},
    {"noStroke", "bar(...) and polygon(points, fill: true) fill without an outline here"},
    {"size", "p5's size(w, h) is canvas(w, h) here"},
    {"createCanvas", "p5's createCanvas(w, h) is canvas(w, h) here"},
    {"width", "the canvas is getmaxx() + 1 pixels wide"},
    {"height", "the canvas is getmaxy() + 1 pixels high"},
    {"pushMatrix", "push() saves the graphics state, transform included, and pop() restores "
                   "it; a with block does both"},
    {"popMatrix", "push() saves the graphics state, transform included, and pop() restores "
                  "it; a with block does both"},
    {"resetMatrix", "a transform statement lasts until its block ends; push() and pop(), or a "
                    "with block, bring the previous one back"},
    {"println", "print(...) prints its values and a newline"},
    {"frameCount", "inside frames(n) { ... } the frame number is frame (0, 1, ...) and t runs "
                   "from 0 to 1"},
    {"TWO_PI", "angles are degrees here: a full turn is 360"},
    {"HALF_PI", "angles are degrees here: a quarter turn is 90"},
    {"QUARTER_PI", "angles are degrees here: an eighth of a turn is 45"},
    {"TAU", "angles are degrees here: a full turn is 360"},
    {"beginShape", "collect the points in a list and draw them with polygon(points)"},
    {"vertex", "collect the points in a list and draw them with polygon(points)"},
    {"endShape", "collect the points in a list and draw them with polygon(points)"},
    {"textSize", "the text size is text(x, y, s, size: n) or font(name, n)"},
    {"rotateX", "the 3D rotations are rotate_x(deg), rotate_y(deg) and rotate_z(deg)"},
    {"rotateY", "the 3D rotations are rotate_x(deg), rotate_y(deg) and rotate_z(deg)"},
    {"rotateZ", "the 3D rotations are rotate_x(deg), rotate_y(deg) and rotate_z(deg)"},
    /* C and Turbo C */
    {"printf", "print(...) prints its values separated by spaces: print(\"x =\", x)"},
    {"NULL", "nil is the value that means none"},
    {"sizeof", "len(list) is the number of items"},
    {"malloc", "lists grow as needed: let a = [], then push(a, x)"},
    {"scanf", "a script reads no input: give values on the command line with -D name=value"},
    {"rand", "random(n) is an integer 0..n-1 (as Turbo C's random), random() a number 0..1"},
    {"srand", "seed(n) restarts random()"},
    {"randomize", "random() starts from a fixed seed, so a script draws the same picture every "
                  "run; seed(n) picks another sequence"},
    {"clrscr", "cleardevice() clears the screen"},
    {"exit", "a script ends after its last statement; error(message) stops it with a message"},
    {NULL, NULL},
};

const char *bi_habit_hint(const char *name)
{
    for (int i = 0; habits[i].name; i++)
        if (strcmp(habits[i].name, name) == 0)
            return habits[i].hint;
    return NULL;
}
