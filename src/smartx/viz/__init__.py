"""Layer 6: pictures a person looks at: step pictures, per-view previews."""
