"""The web console (``/console``): static pages and plain ES modules served from this
package, talking only to the public API with the key the user types in."""
